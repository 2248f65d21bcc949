# Fig. S3: sigma(gamma) - sigma(0) against gamma at one (mu, phi) for several gamma0 (solid),
# and the frictionless loop (dotted). The supplement plots the raw strain and stress (it speaks
# of "the second linear region for gamma > 1e-6"), so the axes are not scaled by gamma0.
# Data: datadir/loop.dat, one block per gamma0 (first line the title), columns:
#   strain stress_change gamma0 mu
# datadir/frictionless.dat, the same for the mu = 0 shears.
load scriptdir.'/style.gp'
F = datadir.'/loop.dat'
FL = datadir.'/frictionless.dat'
stats F using 0 nooutput name "B"
stats FL using 0 nooutput name "BF"
stats F using 1:2 nooutput name "V"
if (!exists("V_records")) { set xrange [0:6]; set yrange [-1:1]; @nodata }

# Both axes in units of a power of ten of their largest value.
ex = exists("V_records") ? exp10(abs(V_max_x) > abs(V_min_x) ? abs(V_max_x) : abs(V_min_x)) : 0
ey = exists("V_records") ? exp10(abs(V_max_y) > abs(V_min_y) ? abs(V_max_y) : abs(V_min_y)) : 0
set format x "%g"
set format y "%g"
set xlabel sprintf("strain γ / 10^{%d}", ex)
set ylabel sprintf("(σ(γ) − σ(0)) / (10^{%d} k_n)", ey)
set key top left
plot for [i=0:B_blocks-1] F index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines lw 2 lt i+1 title columnheader(1), \
     for [i=0:BF_blocks-1] FL index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines dt 3 lw 2.5 lc rgb 'black' \
       title columnheader(1)
