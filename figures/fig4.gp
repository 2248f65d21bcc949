# Fig. 4: the scaling plot G/G_lin against x = gamma0 / (mu^b1 (phi - phi_c)^b2), log-log, one
# colour per mu and one symbol per gamma0 (the points' mu_index, gamma0_index), the key right of
# the plot; points the fit used are filled, excluded ones (second plateau, no G_lin, ...) open.
# The line is F(x) = 1 / (1 + exp(A0 + A1 ln x)) with the fitted A0, A1. G/G_lin <= 0 cannot sit
# on the log axis: counted in the key and marked on the bottom axis (style.gp).
# Data: datadir/points.dat, one block per (gamma0, mu) (first line the title), columns:
#   x G_over_G_lin used reason mu gamma0 dphi phi sample mu_index gamma0_index
# datadir/mu_key.dat, one block per mu (its key title), one row: mu mu_index
# datadir/gamma0_key.dat, one block per gamma0 (its key title), one row: gamma0 gamma0_index
# datadir/fit.dat, one row: b1 b1_error b2 b2_error A0 A0_error A1 A1_error c c_error
#   converged used points
load scriptdir.'/style.gp'
@logxy
set xtics 100   # a label every other decade: the x axis spans many
F = datadir.'/points.dat'
MK = datadir.'/mu_key.dat'
GK = datadir.'/gamma0_key.dat'
stats F using 0 nooutput name "B"
stats MK using 0 nooutput name "BM"
stats GK using 0 nooutput name "BG"
stats F using (lpos($1)):(lpos($2)) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-3:1e3]; set yrange [1e-2:2]; @nodata }
b1 = b1e = b2 = b2e = A0 = A1 = c = ce = NaN
stats datadir.'/fit.dat' using (b1 = $1, b1e = $2, b2 = $3, b2e = $4, A0 = $5, A1 = $7, \
                                c = $9, ce = $10, 0) nooutput name "FIT"
Fx(x) = finite(A0) && finite(A1) ? 1.0 / (1.0 + exp(A0 + A1 * log(x))) : NaN
# Each block's colour (its mu) and symbol (its gamma0; open: pt - 1, as style.gp's open()); the
# down triangle is the censoring mark's.
gpt(k) = int(word("7 5 9 13 15", (k - 1) % 5 + 1))
array MI[B_blocks]
array GI[B_blocks]
do for [i=1:B_blocks] {
  MI[i] = 1; GI[i] = 1
  stats F index i-1 using (finite($10) ? MI[i] = int($10) : 0, finite($11) ? GI[i] = int($11) : 0, 0) nooutput
}
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
@cutaxis

set xlabel "x = γ_0 / (μ^{b_1} (φ − φ_c)^{b_2})"
set ylabel "G / G^{(lin)}"
# The key right of the plot at a fixed place (gnuplot's estimate of its width would squeeze the
# plot); the fit's exponents above both, centred on the figure.
set label 97 sprintf("b_1 = %.2f ± %.2f,  b_2 = %.2f ± %.2f,  c = %.2f ± %.2f", \
                     b1, b1e, b2, b2e, c, ce) at screen 0.5, screen 0.96 center font f14
set tmargin at screen 0.9
set rmargin at screen 0.56
set key at screen 0.58, graph 1 left top vertical Left reverse samplen 1.5 font f12
set samples 300
plot for [i=1:B_blocks] F index i-1 using 1:($3 == 1 ? pos($2) : NaN) \
       with points lt MI[i] pt gpt(GI[i]) notitle, \
     for [i=1:B_blocks] F index i-1 using 1:($3 == 1 ? NaN : pos($2)) \
       with points lt MI[i] pt gpt(GI[i]) - 1 notitle, \
     for [i=1:B_blocks] F index i-1 using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt MI[i] notitle, \
     for [k=1:BM_blocks] MK index k-1 using (NaN):(NaN) with points lt k pt 7 title columnheader(1), \
     for [k=1:BG_blocks] GK index k-1 using (NaN):(NaN) with points pt gpt(k) lc rgb 'black' \
       title columnheader(1), \
     NaN with points pt 6 lc rgb 'black' title "open: not in the fit", \
     Fx(x) with lines lw 2 lc rgb 'black' title "F(x)", \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G/G^{(lin)}")
