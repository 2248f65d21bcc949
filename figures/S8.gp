# Fig. S8: G_lin - G0 against phi - phi_c, log-log, one series per mu (the manifest's list),
# the states the fit used; the dashed line has slope 1/2 (a = 1/2), through the geometric
# centre of the data. Inset: the fitted exponent a against mu (log x), with a = 1/2.
# Data: datadir/dG.dat, one block per mu (first line the title), columns:
#   dphi dG G_lin G0 used mu phi sample
# datadir/a.dat, one row per mu of the fit: mu a a_error converged
# A used state with dG <= 0 or phi - phi_c <= 0 cannot sit on the log axes: counted in the key,
# and marked on the bottom axis at its phi - phi_c when that is > 0 (style.gp).
load scriptdir.'/style.gp'
@logxy
F = datadir.'/dG.dat'
A = datadir.'/a.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):($5 == 1 ? lpos($2) : NaN) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-4:1e-1]; set yrange [1e-3:1]; @nodata; set label 99 at graph 0.3, graph 0.6 } \
else {
  # a decade of headroom above the data for the key (top left), so that it sits on no point
  set yrange [10**floor(V_min_y) : 10**(ceil(V_max_y) + 1)]
}
stats F using ($5 == 1 ? lpos($2) - 0.5 * lpos($1) : NaN) nooutput name "R"
ref = exists("R_mean") ? 10**R_mean : NaN
stats F using ($5 == 1 ? (cut($1) || cut($2)) : 0) nooutput name "CUT"
ncut = counted("CUT")
@cutaxis

set multiplot
set xlabel "φ − φ_c"
set ylabel "(G^{(lin)} − G_0) / k_n"
set key top left
plot for [i=0:B_blocks-1] F index i using 1:($5 == 1 ? pos($2) : NaN) with points lt i+1 \
       title columnheader(1), \
     for [i=0:B_blocks-1] F index i using (pos($1)):($5 == 1 ? cutat($2) : NaN) axes x1y2 \
       @cutmark lt i+1 notitle, \
     ref * sqrt(x) with lines dt 2 lw 1.5 lc rgb 'black' title "slope 1/2", \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "state", "G^{(lin)} − G_0 or φ − φ_c")

# The inset, bottom right (the data rise to the top right).
unset label 99
set origin 0.56, 0.17
set size 0.41, 0.4
unset logscale y
set autoscale y   # not the main plot's range
set format y "%.2f"
set xlabel "μ" offset 0, 0.8
set ylabel "a" offset 1.5, 0
set tics scale 0.6 font f11
set xlabel font f12
set ylabel font f12
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
unset key
stats A using (lpos($1)):($4 == 1 ? $2 : NaN) nooutput name "VA"
if (!exists("VA_records")) {
  set xrange [1e-2:1]; set yrange [0:1]
  set label 98 "no converged fit" at graph 0.5, graph 0.75 center front font f11
} else { set autoscale xfix; set autoscale yfix }
set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb 'white' fs solid noborder
plot A using (pos($1)):($4 == 1 ? $2 : NaN):3 with yerrorbars lt 1 ps 0.8, \
     0.5 with lines dt 2 lc rgb 'black'
unset multiplot
