# Fig. S1: G against omega at one (mu, gamma0), one series per phi - phi_c (phi_c of each
# shear's own sample), log-log.
# Dashed: G_static of each series' state (the stiffness matrix, SPEC §7: the limit omega -> 0),
# drawn across that series' omega range.
# Data: datadir/G.dat, one block per phi - phi_c (first line the title), columns:
#   omega G G_loss dphi phi phi_c mu gamma0 key
# datadir/static.dat, one block per series of G.dat: omega G_static G_stuck dphi phi key
# G <= 0 and G_static <= 0 cannot sit on the log axis: counted in the key (a static line once per
# series) and marked on the bottom axis (style.gp).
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
nstatic = 0
do for [i=0:B_blocks-1] {
  stats S index i using (cut($2)) nooutput name "SCUT"
  nstatic = nstatic + (exists("SCUT_max") && SCUT_max > 0 ? 1 : 0)
  undefine SCUT_*
}
@cutaxis
@keyout
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with linespoints lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     for [i=0:B_blocks-1] S index i using 1:(pos($2)) with lines dt 2 lw 1.5 lt i+1 notitle, \
     for [i=0:B_blocks-1] S index i using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' title "G_{static} (ω → 0)", \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G"), \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' \
       title (nstatic > 0 ? sprintf("%d G_{static} ≤ 0 not drawn", nstatic) : "")
