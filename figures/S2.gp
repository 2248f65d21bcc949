# Fig. S2: the loss modulus G'' against omega at one (mu, gamma0), one series per phi - phi_c,
# log-log; the dashed line is G'' proportional to omega (Kelvin-Voigt), through the geometric
# mean of G''/omega over all points.
# G'' <= 0 cannot sit on the log axis: counted in the key and marked on the bottom axis
# (style.gp). The key sits right of the plot, off the curves.
# Data: datadir/G.dat as Fig. S1: omega G G_loss dphi phi phi_c mu gamma0 key converged
# A shear whose G did not converge over its cycles (converged 0: its last two cycles' G differ by
# more than 0.05 of the last) is ringed by an open black circle, "not converged" in the key; an
# unknown one (NaN, fewer than 3 cycles) is drawn plain. The ranges are whole decades padded so
# that no point sits on the frame (style.gp, declo/dechi).
load scriptdir.'/style.gp'
@logxy
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):(lpos($3)) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-4:1e-1]; set yrange [1e-4:1]; @nodata }
stats F using (lpos($1) == lpos($1) ? lpos($3 / $1) : NaN) nooutput name "R"
ref = exists("R_mean") ? 10**R_mean : NaN
stats F using (cut($3)) nooutput name "CUT"
ncut = counted("CUT")
stats F using ($10 == 0 ? 1 : 0) nooutput name "NCV"
nncv = counted("NCV")
# the ranges (after every stats: stats honours them)
if (exists("V_records")) {
  set xrange [declo(V_min_x, V_max_x):dechi(V_min_x, V_max_x)]
  set yrange [declo(V_min_y, V_max_y):dechi(V_min_y, V_max_y)]
}
@cutaxis

set xlabel "angular frequency ω τ"
set ylabel "loss modulus G'' / k_n"
@keyout
set key width -1   # the series titles are long: keyout's narrower columns overlap them
plot for [i=0:B_blocks-1] F index i using 1:(pos($3)) with linespoints lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using (pos($1)):(cutat($3)) axes x1y2 @cutmark lt i+1 notitle, \
     F using 1:($10 == 0 ? pos($3) : NaN) with points pt 6 ps 2.6 lw 1.5 lc rgb 'black' notitle, \
     NaN with points pt 6 ps 2.6 lw 1.5 lc rgb 'black' title (nncv > 0 ? "not converged" : ""), \
     ref * x with lines dt 2 lw 1.5 lc rgb 'black' title "G'' ∝ ω", \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G''")
