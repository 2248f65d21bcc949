# Finite size (issue 14): against 1/sqrt(N), one series per mu of finite_size.mu, from the
# preset's own N and the finite-size chains (same protocol, static phi_c and G_lin), four panels:
# the jamming point phi_c and the coordination number Z0 at phi_c (top: mean over the samples
# with its standard error), G0 and the exponent a of G_lin = G0 + A (phi - phi_c)^a (bottom: the
# fit_g0_dz of each N, with its error, phi_c's included). N grows to the left. A G0 or a whose fit
# did not converge is not drawn: the key counts them. One key below the panels.
# Data: datadir/finite_size.dat, one block per mu (first line the title), columns:
#   N inv_sqrt_N mu samples phi_c phi_c_error Z0 Z0_error G0 G0_error a a_error converged
load scriptdir.'/style.gp'
eval canvas(1.3, 1.6)
F = datadir.'/finite_size.dat'
stats F using 0 nooutput name "B"
stats F using 2:5 nooutput name "V"
stats F using (finite($1) && $13 != 1 ? 1 : 0) nooutput name "NC"
nnc = counted("NC")
set xlabel "1 / √N"
set xtics 0.02
if (!exists("V_records")) { set xrange [0:0.05]; @nodata } \
else { set xrange [0:1.15 * V_max_x] }
# the panels at fixed places: the key below them all (drawn with the last panel)
set multiplot
px(k) = k == 0 ? 0.11 : 0.61
py(r) = r == 0 ? 0.62 : 0.17
unset key
set lmargin at screen px(0); set rmargin at screen px(0) + 0.36
set tmargin at screen py(0) + 0.345; set bmargin at screen py(0)
set format y "%.3f"
set ylabel "φ_c"
plot for [i=0:B_blocks-1] F index i using 2:5:6 with yerrorlines lt i+1 notitle
unset label 99
set lmargin at screen px(1); set rmargin at screen px(1) + 0.36
set format y "%.2f"
set ylabel "Z_0 at φ_c"
set yrange [*:*]
plot for [i=0:B_blocks-1] F index i using 2:7:8 with yerrorlines lt i+1 notitle
set lmargin at screen px(0); set rmargin at screen px(0) + 0.36
set tmargin at screen py(1) + 0.345; set bmargin at screen py(1)
set format y "%.2g"
set ylabel "G_0 / k_n"
plot for [i=0:B_blocks-1] F index i using 2:($13 == 1 ? $9 : NaN):10 with yerrorlines lt i+1 notitle
set lmargin at screen px(1); set rmargin at screen px(1) + 0.36
set ylabel "exponent a"
set key at screen 0.5, screen 0.01 center bottom vertical maxrows 2 Left reverse samplen 2 \
  width 2 font f14
plot for [i=0:B_blocks-1] F index i using 2:($13 == 1 ? $11 : NaN):12 with yerrorlines lt i+1 \
       title columnheader(1), \
     NaN with points pt 2 lc rgb 'black' \
       title (nnc > 0 ? sprintf("%d fit%s of G_0 and a not converged", nnc, nnc == 1 ? "" : "s") : "")
unset multiplot
