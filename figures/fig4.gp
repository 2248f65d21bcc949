# Fig. 4: the scaling plot G/G_lin against x = gamma0 / (mu^b1 (phi - phi_c)^b2), log-log: the
# colour of a point is its phi - phi_c (the colour box), its symbol its gamma0 and its size its
# mu (the points' dphi, gamma0_index, mu_index); points the fit used are filled, excluded ones
# (second plateau, no G_lin, ...) open. A mu or gamma0 with no point drawn has no key line.
# Solid: our F(x) = 1 / (1 + exp(A0 + A1 ln x)) with the fitted A0, A1 (fit.dat). Dashed: the
# paper's, Eq. (S16) of its supplement, F(x) = 1 / (1 + exp(sum_n A_n (ln x)^n)) with N_n = 1,
# A0 = -1.13, A1 = 1.13 (c ~ A1), for its x with b1 = 1.00, b2 = 0.90; drawn against our x
# (our fitted b1, b2), so it shows the paper's shape of F, not its collapse of our points.
# G/G_lin <= 0 cannot sit on the log axis: counted in the key and marked on the bottom axis
# (style.gp). The key right of the plot on a wider canvas, at a fixed place.
# Data: datadir/points.dat, one block per (gamma0, mu) (first line the title), columns:
#   x G_over_G_lin used reason mu gamma0 dphi phi sample mu_index gamma0_index
# datadir/mu_key.dat, one block per mu (its key title), one row: mu mu_index
# datadir/gamma0_key.dat, one block per gamma0 (its key title), one row: gamma0 gamma0_index
# datadir/fit.dat, one row: b1 b1_error b2 b2_error A0 A0_error A1 A1_error c c_error
#   converged used points
load scriptdir.'/style.gp'
eval canvas(1.5, 1)
@logxy
set xtics 100   # a label every other decade: the x axis spans many
F = datadir.'/points.dat'
MK = datadir.'/mu_key.dat'
GK = datadir.'/gamma0_key.dat'
stats F using 0 nooutput name "B"
stats MK using 0 nooutput name "BM"
stats GK using 0 nooutput name "BG"
stats F using (lpos($1)):(lpos($2)) nooutput name "V"
stats F using (lpos($1) == lpos($1) ? lpos($7) : NaN) nooutput name "D"
if (!exists("V_records")) { set xrange [1e-3:1e3]; set yrange [1e-2:2]; @nodata }
b1 = b1e = b2 = b2e = A0 = A1 = c = ce = NaN
stats datadir.'/fit.dat' using (b1 = $1, b1e = $2, b2 = $3, b2e = $4, A0 = $5, A1 = $7, \
                                c = $9, ce = $10, 0) nooutput name "FIT"
Fx(x) = finite(A0) && finite(A1) ? 1.0 / (1.0 + exp(A0 + A1 * log(x))) : NaN
# the paper's F, Eq. (S16): N_n = 1, A0 = -1.13 +- 0.22, A1 = 1.13 +- 0.02
pA0 = -1.13; pA1 = 1.13
Fp(x) = 1.0 / (1.0 + exp(pA0 + pA1 * log(x)))
# Each block's symbol (its gamma0; open: pt - 1, as style.gp's open()) and size (its mu); the down
# triangle is the censoring mark's.
gpt(k) = int(word("7 5 9 13 15", (k - 1) % 5 + 1))
mps(k) = 1.1 + 0.6 * ((k - 1) % 5)
array MI[B_blocks]
array GI[B_blocks]
do for [i=1:B_blocks] {
  MI[i] = 1; GI[i] = 1
  stats F index i-1 using (finite($10) ? MI[i] = int($10) : 0, finite($11) ? GI[i] = int($11) : 0, 0) nooutput
}
# a point drawn (or marked on the axis): finite x > 0 and a finite G/G_lin
drawn(x, g) = (x > 0 && finite(g)) ? 1 : 0
array MN[BM_blocks > 0 ? BM_blocks : 1]
array GN[BG_blocks > 0 ? BG_blocks : 1]
do for [k=1:BM_blocks] { MN[k] = 0 }
do for [k=1:BG_blocks] { GN[k] = 0 }
stats F using (k = int($10), (k >= 1 && k <= BM_blocks ? MN[k] = MN[k] + drawn($1, $2) : 0), \
               k = int($11), (k >= 1 && k <= BG_blocks ? GN[k] = GN[k] + drawn($1, $2) : 0), 0) \
  nooutput name "N"
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
@cutaxis

# the colour: log10(phi - phi_c), over whole decades
set palette defined (0 '#0D0887', 1 '#6A00A8', 2 '#B12A90', 3 '#E16462', 4 '#FCA636')
set logscale cb
set format cb logfmt
if (exists("D_records")) { set cbrange [10**floor(D_min):10**ceil(D_max > D_min ? D_max : D_min + 1)] } \
else { set cbrange [1e-4:1e-1] }
set cblabel "φ − φ_c" offset -0.5, 0
set colorbox vertical user origin screen 0.655, screen 0.16 size screen 0.018, screen 0.66

set xlabel "x = γ_0 / (μ^{b_1} (φ − φ_c)^{b_2})"
set ylabel "G / G^{(lin)}"
# The key right of the plot and its colour box at a fixed place (gnuplot's estimate of its width
# would squeeze the plot); the fit's exponents above both, centred on the figure.
set label 97 sprintf("b_1 = %.2f ± %.2f,  b_2 = %.2f ± %.2f,  c = %.2f ± %.2f", \
                     b1, b1e, b2, b2e, c, ce) at screen 0.5, screen 0.96 center font f14
set tmargin at screen 0.9
set rmargin at screen 0.62
set key at screen 0.73, graph 1 left top vertical Left reverse samplen 1.5 font f12
set samples 300
plot for [i=1:B_blocks] F index i-1 using 1:($3 == 1 ? pos($2) : NaN):(pos($7)) \
       with points pt gpt(GI[i]) ps mps(MI[i]) lc palette notitle, \
     for [i=1:B_blocks] F index i-1 using 1:($3 == 1 ? NaN : pos($2)):(pos($7)) \
       with points pt gpt(GI[i]) - 1 ps mps(MI[i]) lc palette notitle, \
     for [i=1:B_blocks] F index i-1 using (pos($1)):(cutat($2)):(pos($7)) axes x1y2 \
       @cutmark lc palette notitle, \
     for [k=1:BM_blocks] MK index k-1 using (NaN):(NaN) with points pt 7 ps mps(k) \
       lc rgb 'black' title (MN[k] > 0 ? columnheader(1) : ""), \
     for [k=1:BG_blocks] GK index k-1 using (NaN):(NaN) with points pt gpt(k) ps 1.3 lc rgb 'black' \
       title (GN[k] > 0 ? columnheader(1) : ""), \
     NaN with points pt 6 ps 1.3 lc rgb 'black' title "open: not in the fit", \
     Fx(x) with lines lw 2 lc rgb 'black' title "F(x), our fit", \
     Fp(x) with lines lw 2 dt 2 lc rgb '#009E73' title "paper (Eq. S16)", \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G/G^{(lin)}")
