# Fig. S1: G against omega at one (mu, gamma0), one series per phi - phi_c (phi_c of each
# shear's own sample), log-log.
# Dashed: G_static of each series' state (the stiffness matrix, SPEC §7: the limit omega -> 0),
# drawn across that series' omega range.
# Data: datadir/G.dat, one block per phi - phi_c (first line the title), columns:
#   omega G G_loss dphi phi phi_c mu gamma0 key converged
# datadir/static.dat, one block per series of G.dat: omega G_static G_stuck dphi phi key
# G <= 0 and G_static <= 0 cannot sit on the log axis: counted in the key (a static line once per
# series) and marked on the bottom axis (style.gp).
# A shear whose G did not converge over its cycles (converged 0: its last two cycles' G differ by
# more than 0.05 of the last) is ringed by an open black circle, "not converged" in the key; an
# unknown one (NaN, fewer than 3 cycles) is drawn plain. The ranges are whole decades padded so
# that no point sits on the frame (style.gp, declo/dechi).
load scriptdir.'/style.gp'
@logxy
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):(lpos($2)) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-4:1e-1]; set yrange [1e-3:1]; @nodata }

set xlabel "angular frequency ω τ"
set ylabel "storage modulus G / k_n"
S = datadir.'/static.dat'
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
stats F using ($10 == 0 ? 1 : 0) nooutput name "NCV"
nncv = counted("NCV")
nstatic = 0
do for [i=0:B_blocks-1] {
  stats S index i using (cut($2)) nooutput name "SCUT"
  nstatic = nstatic + (exists("SCUT_max") && SCUT_max > 0 ? 1 : 0)
  undefine SCUT_*
}
stats S using (lpos($1)):(lpos($2)) nooutput name "VS"
# the ranges (after every stats: stats honours them): the shears and the static lines
if (exists("V_records")) {
  ylo = V_min_y; yhi = V_max_y
  if (exists("VS_records")) { ylo = VS_min_y < ylo ? VS_min_y : ylo; yhi = VS_max_y > yhi ? VS_max_y : yhi }
  set xrange [declo(V_min_x, V_max_x):dechi(V_min_x, V_max_x)]
  set yrange [declo(ylo, yhi):dechi(ylo, yhi)]
}
@cutaxis
@keyout
set key width -1   # the series titles are long: keyout's narrower columns overlap them
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with linespoints lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     for [i=0:B_blocks-1] S index i using 1:(pos($2)) with lines dt 2 lw 1.5 lt i+1 notitle, \
     for [i=0:B_blocks-1] S index i using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     F using 1:($10 == 0 ? pos($2) : NaN) with points pt 6 ps 2.6 lw 1.5 lc rgb 'black' notitle, \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' title "G_{static} (ω → 0)", \
     NaN with points pt 6 ps 2.6 lw 1.5 lc rgb 'black' title (nncv > 0 ? "not converged" : ""), \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G"), \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' \
       title (nstatic > 0 ? sprintf("%d G_{static} ≤ 0 not drawn", nstatic) : "")
