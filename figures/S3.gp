# Fig. S3: sigma(gamma) - sigma(0) against gamma at one (mu, phi) for several gamma0 (solid),
# and the frictionless loop (black, thin, long dashes), each later loop thinner and dashed on top of
# the wide solid first one, so that every loop shows where they coincide; the key names mu (its
# title). The supplement plots the raw strain and stress (it speaks
# of "the second linear region for gamma > 1e-6"), so the axes are not scaled by gamma0. When the
# largest loop is over 10 times wider than the smallest gamma0's or the frictionless one (which then
# vanish at its scale), a second panel on the right draws the smallest gamma0's loop beside the
# frictionless one at their own scale.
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
# the smallest gamma0's loop (the last block) and the frictionless loops
if (exists("V_records") && B_blocks > 1) { stats F index B_blocks-1 using 1:2 nooutput name "SM" }
stats FL using 1:2 nooutput name "VF"
wsmall = 0
if (exists("SM_records")) { wsmall = SM_max_x }
if (exists("VF_records")) { wsmall = VF_max_x > wsmall ? VF_max_x : wsmall }
zoom = exists("V_records") && wsmall > 0 && V_max_x > 10 * wsmall
if (zoom) { eval canvas(1.6, 1) }

# Both axes in units of a power of ten of their largest value.
ex = exists("V_records") ? exp10(abs(V_max_x) > abs(V_min_x) ? abs(V_max_x) : abs(V_min_x)) : 0
ey = exists("V_records") ? exp10(abs(V_max_y) > abs(V_min_y) ? abs(V_max_y) : abs(V_min_y)) : 0
set format x "%g"
set format y "%g"
set xlabel sprintf("strain γ / 10^{%d}", ex)
set ylabel sprintf("(σ(γ) − σ(0)) / (10^{%d} k_n)", ey)
# mu of the frictional loops (column 4), as the key's title: "μ = 10^{-6}", "μ = 3×10^{-6}"
stats F using 4 nooutput name "MU"
mutext(m) = m == 0 ? "0" : (m >= 0.1 && m < 1e4 ? gprintf("%g", m) : \
  (abs(m / 10**floor(log10(m) + 1e-9) - 1) < 1e-6 ? sprintf("10^{%d}", floor(log10(m) + 1e-9)) : \
   sprintf("%g×10^{%d}", m / 10**floor(log10(m) + 1e-9), floor(log10(m) + 1e-9))))
set key top left title (exists("MU_mean") && finite(MU_mean) ? "μ = ".mutext(MU_mean) : "") left
dtk(i) = i == 0 ? 1 : i + 1
lwk(i) = i == 0 ? 5 : 2
if (zoom) { set multiplot layout 1, 2 }
plot for [i=0:B_blocks-1] F index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines lw lwk(i) dt dtk(i) lt i+1 title columnheader(1), \
     for [i=0:BF_blocks-1] FL index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines dt (8, 5) lw 1.5 lc rgb 'black' \
       title columnheader(1)
if (zoom) {
  # the small loops at their own scale: the smallest gamma0's (its colour) and the frictionless
  lx = 0; ly = 0
  if (exists("SM_records")) { lx = SM_max_x; ly = abs(SM_max_y) > abs(SM_min_y) ? abs(SM_max_y) : abs(SM_min_y) }
  if (exists("VF_records")) {
    lx = VF_max_x > lx ? VF_max_x : lx
    fy = abs(VF_max_y) > abs(VF_min_y) ? abs(VF_max_y) : abs(VF_min_y)
    ly = fy > ly ? fy : ly
  }
  ex = exp10(lx); ey = exp10(ly)
  set xlabel sprintf("strain γ / 10^{%d}", ex)
  set ylabel sprintf("(σ(γ) − σ(0)) / (10^{%d} k_n)", ey)
  set key top left title "the smallest γ_0, zoomed" left
  k = B_blocks - 1
  plot F index k using ($1 / 10.0**ex):($2 / 10.0**ey) with lines lw lwk(k) dt dtk(k) lt k+1 title columnheader(1), \
       for [i=0:BF_blocks-1] FL index i using ($1 / 10.0**ex):($2 / 10.0**ey) with lines dt (8, 5) lw 1.5 lc rgb 'black' \
         title columnheader(1)
  unset multiplot
}
