# Fig. 1: the storage modulus G against the strain amplitude gamma0 at one phi, one series per
# mu (the frictionless mu = 0 last), log-log, every mu of the preset keyed. The bars are each
# shear's last-cycle change |G_n - G_n-1| of its per-cycle G (the report's error of G; none when
# the shear ran fewer than 3 cycles).
# Data: datadir/G.dat, one block per mu (blocks separated by two blank lines, the block's first
# line is its title), columns: gamma0 G G_error G_loss mu phi key. G <= 0 cannot sit on the log
# axis: counted in the key and marked on the bottom axis (style.gp, cut).
load scriptdir.'/style.gp'
@logxy
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using (lpos($1)):(lpos($2)) nooutput name "V"
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
# (after every stats: stats honours the ranges)
if (!exists("V_records")) { set xrange [1e-8:1e-2]; set yrange [1e-3:1]; @nodata } \
else {  # whole decades, no point on the frame
  set xrange [declo(V_min_x, V_max_x):dechi(V_min_x, V_max_x)]
  set yrange [declo(V_min_y, V_max_y):dechi(V_min_y, V_max_y)]
}
@cutaxis
# a bar's ends (an unknown error draws none; a lower end <= 0 stops at the axis)
gerr(e) = finite(e) ? e : 0

set xlabel "strain amplitude γ_0"
set ylabel "storage modulus G / k_n"
set key bottom left
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with lines lt i+1 notitle, \
     for [i=0:B_blocks-1] F index i using 1:(pos($2)):(pos($2) - gerr($3)):(pos($2) + gerr($3)) \
       with yerrorbars lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G")
