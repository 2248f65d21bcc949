# The protocol figure: the jamming point phi_c against the relaxation per compression step below
# phi_c (log x: the mean tau relaxed at the saved states within 0.005 below phi_c; under FIRE its
# iterations x dt), one colour per mu, one symbol per method (cold rule: circles, rule of rest by
# the dynamics: squares, by FIRE: triangles). The mean over the samples with the samples'
# standard deviation as bars, and each sample as a small open symbol of its colour and method.
# A point with no relaxation to show (no saved state below its phi_c, or a value <= 0) has no
# place on the log axis: counted in the key and marked on the left axis at its phi_c.
# Data: datadir/protocol.dat, one block per mu (first line the title), one row per (rule,
#   t_relax_min), columns: relax_per_step relax_per_step_spread phi_c phi_c_spread Z0 Z0_spread
#   samples family mu t_relax_min force_tol P_floor mu_index (family: 0 cold, 1 rest, 2 FIRE)
# datadir/samples.dat, one row per find_phic: relax_per_step phi_c Z0 family mu t_relax_min
#   force_tol P_floor mu_index key compress
load scriptdir.'/style.gp'
# Whole decades, as every log axis here (style.gp); the y axis is linear.
set logscale x; set format x logfmt; set autoscale x; set offsets 0, 0, graph 0.08, graph 0.08
F = datadir.'/protocol.dat'
S = datadir.'/samples.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):3 nooutput name "V"
if (!exists("V_records")) { set xrange [10:1e4]; set yrange [0.8:0.85]; @nodata }
# Points with a phi_c but nothing to draw on the x axis: counted, and marked on the left axis.
# (gnuplot skips a row whose NaN it reads as a number, so column 1's NaN is read as text.)
hidden(y) = finite(y) && (strcol(1) eq 'NaN' ? 1 : column(1) <= 0)
stats F using (hidden($3)) nooutput name "HID"
nhidden = counted("HID")
set x2range [0:1]; unset x2tics
# filled symbols of the means, open ones of the samples: circle, square, up triangle
ptf(f) = f == 0 ? 7 : (f == 1 ? 5 : 9)
pto(f) = f == 0 ? 6 : (f == 1 ? 4 : 8)

set format y "%.3f"
set xlabel "relaxation per compression step below φ_c (τ; FIRE: iterations × dt)"
set ylabel "jamming point φ_c"
# The key below the plot in two columns: the mu (padded) and the count of points not drawn,
# then the three methods. The count is the first column's last line, below the third method,
# so that its long text runs under an empty place; with it the columns are gnuplot's estimate
# less 20 characters (the svg terminal's estimate would push the first column off the page).
rows = B_blocks + 1 > 4 ? B_blocks + 1 : 4
kw = nhidden > 0 ? -20 : -6
set key outside below center vertical maxrows rows Left reverse width kw samplen 3 font f14
plot for [i=0:B_blocks-1] for [f=0:2] F index i using (pos($1)):($8 == f ? $3 : NaN):4 \
       with yerrorbars lt i+1 pt ptf(f) notitle, \
     S using (pos($1)):2:(pto($4)):9 with points pt variable lc variable ps 1 lw 0.6 notitle, \
     for [i=0:B_blocks-1] F index i using (hidden($3) ? 0.015 : NaN):3 axes x2y1 @cutmark \
       lt i+1 notitle, \
     for [i=0:B_blocks-1] F index i using (NaN):(NaN) with points lt i+1 pt 7 \
       title columnheader(1), \
     for [k=B_blocks+1:rows-1] NaN with points lc rgb 'white' title " ", \
     NaN @cutmark lc rgb (nhidden > 0 ? 'black' : 'white') \
       title (nhidden > 0 ? sprintf("%d point%s with no τ below φ_c not drawn", nhidden, \
                                    nhidden == 1 ? "" : "s") : " "), \
     NaN with points pt 7 lc rgb 'black' title "cold rule (T < T_{th})", \
     NaN with points pt 5 lc rgb 'black' title "rule of rest", \
     NaN with points pt 9 lc rgb 'black' title "rule of rest, FIRE"
