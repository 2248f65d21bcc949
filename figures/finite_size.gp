# Finite size (issue 14): the jamming point phi_c (left) and G0 (right) against 1/sqrt(N), one
# series per mu of finite_size.mu, from the preset's own N and the finite-size chains (same
# protocol, static phi_c and G_lin). phi_c: mean over the samples with its standard error;
# G0: the fit_g0_dz of each N, with its error (phi_c's included). N grows to the left.
# A G0 whose fit did not converge is not drawn: the key counts them.
# Data: datadir/finite_size.dat, one block per mu (first line the title), columns:
#   N inv_sqrt_N mu samples phi_c phi_c_error Z0 Z0_error G0 G0_error a a_error converged
load scriptdir.'/style.gp'
F = datadir.'/finite_size.dat'
stats F using 0 nooutput name "B"
stats F using 2:5 nooutput name "V"
stats F using (finite($1) && $13 != 1 ? 1 : 0) nooutput name "NC"
nnc = counted("NC")
set multiplot layout 1, 2
set xlabel "1 / √N"
set key outside below center vertical Left reverse samplen 2 font f14   # off the data, readable
set xtics 0.02
if (!exists("V_records")) { set xrange [0:0.05]; set yrange [0.8:0.85]; @nodata } \
else { set xrange [0:1.15 * V_max_x] }
set format y "%.3f"
set ylabel "φ_c"
# a blank key line when the right panel says what it left out, so both panels keep one height
plot for [i=0:B_blocks-1] F index i using 2:5:6 with yerrorlines lt i+1 title columnheader(1), \
     NaN with points lc rgb 'white' title (nnc > 0 ? " " : "")
unset label 99
set format y "%.2g"
set ylabel "G_0 / k_n"
set yrange [*:*]
plot for [i=0:B_blocks-1] F index i using 2:($13 == 1 ? $9 : NaN):10 with yerrorlines lt i+1 \
       title columnheader(1), \
     NaN with points pt 2 lc rgb 'black' title (nnc > 0 ? sprintf("%d G_0 not converged", nnc) : "")
unset multiplot
