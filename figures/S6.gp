# Fig. S6: G0(mu) against the excess coordination number Z0 - Z_iso (Z_iso = 3, mu > 0), with
# fit_g0_dz's line G0 = c + s (Z0 - Z_iso) over the mu in the line (filled), the one line the
# report judges (proportional when c is within 0); mu whose G0 is not in the line are open. No
# line when the fit stored NaN (too few G0).
# Data: datadir/G0.dat, one row per mu: dZ G0 G0_error mu in_line converged
# datadir/line.dat, one row: slope slope_error intercept intercept_error r_squared n
load scriptdir.'/style.gp'
F = datadir.'/G0.dat'
# The ranges hold the G0 of the line with their bars (and the origin: proportionality is a line
# through it). A G0 not in the line (its fit did not converge) can be far off (-60 at N = 500):
# drawn when inside, else marked at the nearer axis and counted in the key, never dropped.
stats F using 1:($5 == 1 ? $2 - ($3 == $3 ? $3 : 0) : NaN) nooutput name "LO"
stats F using 1:($5 == 1 ? $2 + ($3 == $3 ? $3 : 0) : NaN) nooutput name "HI"
stats F using 1:2 nooutput name "V"
ylo = 0; yhi = 0.1; nout = 0
if (!exists("V_records")) { set xrange [0:1]; set yrange [0:0.1]; @nodata } \
else {
  set xrange [(V_min_x < 0 ? 1.1 * V_min_x : 0) : (V_max_x > 0 ? 1.1 * V_max_x : 0.1)]
  if (exists("LO_records")) {
    ylo = LO_min_y < 0 ? LO_min_y : 0; yhi = HI_max_y > 0 ? HI_max_y : 0.1
    pad = 0.1 * (yhi - ylo); ylo = ylo < 0 ? ylo - pad : 0; yhi = yhi + pad
  } else { ylo = V_min_y < 0 ? 1.1 * V_min_y : 0; yhi = V_max_y > 0 ? 1.1 * V_max_y : 0.1 }
  # counted before the range is set: stats honours it
  stats F using (($5 != 1 && finite($2) && ($2 < ylo || $2 > yhi)) ? 1 : 0) nooutput name "OUT"
  nout = int(OUT_sum)
  set yrange [ylo:yhi]
}
inside(v) = (v >= ylo && v <= yhi) ? v : NaN
atedge(v) = !finite(v) || (v >= ylo && v <= yhi) ? NaN : (v < ylo ? ylo + 0.02 * (yhi - ylo) : yhi - 0.02 * (yhi - ylo))
s = se = c = ce = NaN
stats datadir.'/line.dat' using (s = $1, se = $2, c = $3, ce = $4, 0) nooutput name "L"

set xlabel "Z_0 − Z_{iso}"
set ylabel "G_0 / k_n"
set key top left
set title (finite(s) ? sprintf("G_0 = c + s (Z_0 − Z_{iso}):  c = %.2g ± %.2g,  s = %.3g ± %.2g", c, ce, s, se) : \
           "line not resolved (too few converged G_0)") font f14
plot F using 1:($5 == 1 ? $2 : NaN):3 with yerrorbars lt 1 title "in the line", \
     '' using 1:($5 == 1 ? NaN : inside($2)):3 with yerrorbars lt 2 pt 4 title "not in the line", \
     '' using 1:($5 == 1 ? NaN : atedge($2)) with points lt 2 pt 10 ps 1.6 \
        title (nout > 0 ? sprintf("%d not in the line, off the range", nout) : ""), \
     (finite(s) ? c + s * x : NaN) with lines lw 2 lc rgb 'black' title "fit G_0 = c + s (Z_0 − Z_{iso})"
