# Fig. 2: the intrinsic shear stress sigma(gamma) - sigma(0) against the strain gamma over the
# last cycle, at one (phi, gamma0), one loop per mu (mu = 0 last), linear axes.
# Data: datadir/loop.dat, one block per mu (first line the title), columns:
#   strain stress_change gamma0 mu
load scriptdir.'/style.gp'
F = datadir.'/loop.dat'
stats F using 0 nooutput name "B"
stats F using 1:2 nooutput name "V"
if (!exists("V_records")) { set xrange [0:2]; set yrange [-1:1]; @nodata }

# Both axes in units of a power of ten of their largest value.
ex = exists("V_records") ? exp10(abs(V_max_x) > abs(V_min_x) ? abs(V_max_x) : abs(V_min_x)) : 0
ey = exists("V_records") ? exp10(abs(V_max_y) > abs(V_min_y) ? abs(V_max_y) : abs(V_min_y)) : 0
set format x "%g"
set format y "%g"
set xlabel sprintf("strain γ / 10^{%d}", ex)
set ylabel sprintf("(σ(γ) − σ(0)) / (10^{%d} k_n)", ey)
set key top left
plot for [i=0:B_blocks-1] F index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines lw 2 lt i+1 title columnheader(1)
