# Fig. 2: the intrinsic shear stress sigma(gamma) - sigma(0) against the strain gamma over the
# last cycle, at one (phi, gamma0), one loop per mu (mu = 0 last), linear axes.
# Data: datadir/loop.dat, one block per mu (first line the title), columns:
#   strain stress_change gamma0 mu
load scriptdir.'/style.gp'
F = datadir.'/loop.dat'
stats F using 0 nooutput name "B"
stats F using 1:2 nooutput name "V"
if (!exists("V_records")) { set xrange [0:2e-6]; set yrange [-1e-6:1e-6]; @nodata }

set xlabel "strain γ"
set ylabel "σ(γ) − σ(0)  [k_n]"
set key top left
plot for [i=0:B_blocks-1] F index i using 1:2 with lines lw 2 lt i+1 title columnheader(1)
