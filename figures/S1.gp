# Fig. S1: G against omega at one (mu, gamma0), one series per phi - phi_c (phi_c of each
# shear's own sample), log-log.
# Dashed: G_static of each series' state (the stiffness matrix, SPEC §7: the limit omega -> 0),
# drawn across that series' omega range.
# Data: datadir/G.dat, one block per phi - phi_c (first line the title), columns:
#   omega G G_loss dphi phi phi_c mu gamma0 key
# datadir/static.dat, one block per series of G.dat: omega G_static G_stuck dphi phi key
load scriptdir.'/style.gp'
@logxy
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):(lpos($2)) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-4:1e-1]; set yrange [1e-3:1]; @nodata }

set xlabel "angular frequency ω τ"
set ylabel "storage modulus G / k_n"
set key bottom right
S = datadir.'/static.dat'
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with linespoints lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] S index i using 1:(pos($2)) with lines dt 2 lw 1.5 lt i+1 notitle, \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' title "G_{static} (ω → 0)"
