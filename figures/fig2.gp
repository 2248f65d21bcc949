# Fig. 2: the intrinsic shear stress sigma(gamma) - sigma(0) against the strain gamma over the
# last cycle, at one (phi, gamma0), one loop per mu (mu = 0 last), linear axes.
# Data: datadir/loop.dat, one block per mu (first line the title), columns:
#   strain stress_change gamma0 mu
# The paper's two-branch loop is at mu = 1e-6: a preset with no 0 < mu <= 1e-6 says so on the
# canvas (its loops are not the paper's).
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
# the smallest mu > 0 drawn (within 1e-9 relative of 1e-6 counts as 1e-6)
stats F using ($4 > 0 && $4 <= 1e-6 * (1 + 1e-9) ? 1 : 0) nooutput name "SMALL"
if (exists("V_records") && counted("SMALL") == 0) {
  # above the plot, off the loops
  set title "no μ ≤ 10^{-6} in this preset: not the paper's two-branch loop" \
    font f14 tc rgb '#D55E00'
}
plot for [i=0:B_blocks-1] F index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines lw 2 lt i+1 title columnheader(1)
