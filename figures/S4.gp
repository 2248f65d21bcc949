# Fig. S4: G against phi at one (mu, gamma0) for two samples (initial configurations), log y:
# the shears (symbols) beside G_static of every saved state across the onset (lines); each
# sample's phi_c is a dashed vertical line in its colour. G <= 0 (the unjammed states below
# phi_c) cannot sit on the log axis: counted in the key and marked on the bottom axis (style.gp).
# Data: datadir/G.dat, one block per sample in the manifest's order (first line the title),
#   columns: phi G G_loss sample mu gamma0 key
# datadir/phic.dat, one row per sample: sample phi_c Z0 key (NaN when not given)
# datadir/static.dat, one block per sample: phi G_static G_stuck status sample key
#   unjammed_by_rule, every saved state from one below the sample's onset (phi_c, or a lower
#   first rigid state) through its largest phi (solid: G_static, the limit gamma0, omega -> 0;
#   SPEC §7). A state the rule of rest classed unjammed (unjammed_by_rule 1: still creeping at
#   the pressure floor, docs/rest.md) is below G_th as find_phic takes it: drawn as G = 0 (marked
#   on the axis, counted in the key apart), whatever its stiffness matrix gave.
load scriptdir.'/style.gp'
eval canvas(1, 1.35)
@logy
F = datadir.'/G.dat'
S = datadir.'/static.dat'
gs(g, unjammed) = unjammed > 0 ? 0 : g
stats F using 0 nooutput name "B"
stats F using 1:(lpos($2)) nooutput name "V"
# every static state's phi, drawn or marked on the axis
stats S using 1:(lpos(gs($2, $7))) nooutput name "VL"
stats S using 1 nooutput name "VS"
if (!exists("V_records") && !exists("VL_records")) { set xrange [0.8:0.9]; set yrange [1e-4:1]; @nodata }
array PC[B_blocks]
stats datadir.'/phic.dat' using 2 nooutput name "PS"
# the x range holds the shears, the static states and every phi_c
lo = 1e300; hi = -1e300
if (exists("V_records")) { lo = V_min_x; hi = V_max_x }
if (exists("VS_records")) { lo = VS_min < lo ? VS_min : lo; hi = VS_max > hi ? VS_max : hi }
if (exists("PS_min")) { lo = PS_min < lo ? PS_min : lo; hi = PS_max > hi ? PS_max : hi }
if (hi > lo) { set xrange [lo - 0.05 * (hi - lo) : hi + 0.05 * (hi - lo)] }
do for [k = 1:B_blocks] { PC[k] = NaN }
stats datadir.'/phic.dat' using (k = int($1), (k >= 1 && k <= B_blocks ? PC[k] = $2 : 0), 0) \
  nooutput name "P"
do for [k = 1:B_blocks] {
  if (finite(PC[k])) {
    set arrow k from PC[k], graph 0 to PC[k], graph 1 nohead dt 2 lw 1.5 lt k back
  }
}
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
stats S using ($7 > 0 ? 0 : cut($2)) nooutput name "SCUT"
nscut = counted("SCUT")
stats S using ($7 > 0 ? 1 : 0) nooutput name "RULE"
nrule = counted("RULE")
rulenote(n) = n > 0 ? sprintf("%d state%s the rule of rest classed unjammed (G_{static} taken as 0)", n, n == 1 ? "" : "s") : ""
@cutaxis

set xlabel "packing fraction φ"
set ylabel "storage modulus G / k_n"
# The key off the data: below the plot, one column at a fixed place on a taller canvas (gnuplot's
# estimate of the long entries' width misplaces @keyout's columns).
set bmargin at screen 0.30
set key at screen 0.08, screen 0.01 left bottom vertical Left reverse samplen 2 font f14
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with points lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] S index i using 1:(pos(gs($2, $7))) with lines lw 1.5 lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using 1:(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     for [i=0:B_blocks-1] S index i using 1:(cutat(gs($2, $7))) axes x1y2 @cutmark lt i+1 notitle, \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' title "φ_c of each sample", \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "shear", "G"), \
     NaN @cutmark lc rgb 'black' title cutnote(nscut, "state", "G_{static}"), \
     NaN @cutmark lc rgb 'black' title rulenote(nrule)
