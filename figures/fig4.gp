# Fig. 4: the scaling plot G/G_lin against x = gamma0 / (mu^b1 (phi - phi_c)^b2), log-log, one
# symbol per (gamma0, mu); points the fit used are filled, excluded ones (second plateau, no
# G_lin, ...) open. The line is F(x) = 1 / (1 + exp(A0 + A1 ln x)) with the fitted A0, A1.
# Data: datadir/points.dat, one block per (gamma0, mu) (first line the title), columns:
#   x G_over_G_lin used reason mu gamma0 dphi phi sample
# datadir/fit.dat, one row: b1 b1_error b2 b2_error A0 A0_error A1 A1_error c c_error
#   converged used points
load scriptdir.'/style.gp'
@logxy
F = datadir.'/points.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):(lpos($2)) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-3:1e3]; set yrange [1e-2:2]; @nodata }
b1 = b1e = b2 = b2e = A0 = A1 = c = ce = NaN
stats datadir.'/fit.dat' using (b1 = $1, b1e = $2, b2 = $3, b2e = $4, A0 = $5, A1 = $7, \
                                c = $9, ce = $10, 0) nooutput name "FIT"
Fx(x) = finite(A0) && finite(A1) ? 1.0 / (1.0 + exp(A0 + A1 * log(x))) : NaN

set xlabel "x = γ_0 / (μ^{b_1} (φ − φ_c)^{b_2})"
set ylabel "G / G^{(lin)}"
set title sprintf("b_1 = %.2f ± %.2f,  b_2 = %.2f ± %.2f,  c = %.2f ± %.2f", \
                  b1, b1e, b2, b2e, c, ce) font f14
set key bottom left title "(γ_0, μ)" enhanced maxrows 5 width -2 font f13
set samples 300
plot for [i=0:B_blocks-1] F index i using 1:($3 == 1 ? pos($2) : NaN) \
       with points lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using 1:($3 == 1 ? NaN : pos($2)) \
       with points lt i+1 pt open(i+1) notitle, \
     Fx(x) with lines lw 2 lc rgb 'black' title "F(x)"
