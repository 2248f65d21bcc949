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
if (!exists("V_records")) { set xrange [0:6e-6]; set yrange [-1e-6:1e-6]; @nodata }

set xlabel "strain γ"
set ylabel "σ(γ) − σ(0)  [k_n]"
set key top left
plot for [i=0:B_blocks-1] F index i using 1:2 with lines lw 2 lt i+1 title columnheader(1), \
     for [i=0:BF_blocks-1] FL index i using 1:2 with lines dt 3 lw 2.5 lc rgb 'black' \
       title columnheader(1)
