# Fig. S6: G0(mu) against the excess coordination number Z0 - Z_iso (Z_iso = 3, mu > 0), with
# fit_g0_dz's line G0 = c + s (Z0 - Z_iso) over the mu in the line (filled), the one line the
# report judges (proportional when c is within 0); mu whose G0 is not in the line are open. No
# line when the fit stored NaN (too few G0). The paper says G0 is proportional to Z0 - Z_iso:
# dashed, the line through the origin G0 = s0 (Z0 - Z_iso) fitted here by weighted least squares
# over the same mu (weights 1/G0_error^2; unweighted when an error is unknown), s0 =
# sum w dZ G0 / sum w dZ^2. The origin (and a mu = 0 row, if given) lies inside the frame. An
# unknown error (NaN) is printed as the value alone, never "± nan".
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
  # the origin inside the frame, not on it
  xl = V_min_x < 0 ? V_min_x : 0; xh = V_max_x > 0 ? V_max_x : 0.1
  set xrange [xl - 0.06 * (xh - xl) : xh + 0.1 * (xh - xl)]
  if (exists("LO_records")) {
    ylo = LO_min_y < 0 ? LO_min_y : 0; yhi = HI_max_y > 0 ? HI_max_y : 0.1
    pad = 0.1 * (yhi - ylo); ylo = ylo - pad; yhi = yhi + pad
  } else {
    ylo = V_min_y < 0 ? V_min_y : 0; yhi = V_max_y > 0 ? V_max_y : 0.1
    pad = 0.1 * (yhi - ylo); ylo = ylo - pad; yhi = yhi + pad
  }
  # counted before the range is set: stats honours it
  stats F using (($5 != 1 && finite($2) && ($2 < ylo || $2 > yhi)) ? 1 : 0) nooutput name "OUT"
  nout = int(OUT_sum)
  set yrange [ylo:yhi]
}
inside(v) = (v >= ylo && v <= yhi) ? v : NaN
atedge(v) = !finite(v) || (v >= ylo && v <= yhi) ? NaN : (v < ylo ? ylo + 0.02 * (yhi - ylo) : yhi - 0.02 * (yhi - ylo))
s = se = c = ce = NaN
stats datadir.'/line.dat' using (s = $1, se = $2, c = $3, ce = $4, 0) nooutput name "L"
# the rows not in the line, and mu = 0 rows: key lines only when there are any
stats F using ($5 != 1 && finite($2) ? 1 : 0) nooutput name "NL"
nnl = counted("NL")
stats F using ($4 == 0 && finite($2) ? 1 : 0) nooutput name "MU0"
nmu0 = counted("MU0")
# the line through the origin over the mu in the line (dZ, G0 finite)
inl(d, g) = finite(d) && finite(g) ? 1 : 0
noerr = 0; swxy = 0; swxx = 0; n0 = 0
stats F using ($5 == 1 && inl($1, $2) && !(finite($3) && $3 > 0) ? (noerr = noerr + 1) : 0, 0) \
  nooutput name "E0"
wt(e) = noerr > 0 ? 1 : 1 / (e * e)
stats F using ($5 == 1 && inl($1, $2) ? (swxy = swxy + wt($3) * $1 * $2, \
               swxx = swxx + wt($3) * $1 * $1, n0 = n0 + 1) : 0, 0) nooutput name "W0"
s0 = n0 >= 1 && swxx > 0 ? swxy / swxx : NaN
# its error: 1/sqrt(sum w dZ^2) with weights; from the residuals when unweighted (n0 >= 2)
ss0 = 0
stats F using ($5 == 1 && inl($1, $2) ? (ss0 = ss0 + ($2 - s0 * $1)**2) : 0, 0) nooutput name "R0"
s0e = !finite(s0) ? NaN : (noerr == 0 ? 1 / sqrt(swxx) : (n0 >= 2 ? sqrt(ss0 / (n0 - 1) / swxx) : NaN))
# a value with its error, or the value alone when the error is not known
pm(fmt, v, efmt, e) = finite(e) ? sprintf(fmt." ± ".efmt, v, e) : sprintf(fmt, v)

set xlabel "Z_0 − Z_{iso}"
set ylabel "G_0 / k_n"
@keyout   # off the data
set title (finite(s) ? "G_0 = c + s (Z_0 − Z_{iso}):  c = ".pm("%.2g", c, "%.2g", ce).",  s = ".pm("%.3g", s, "%.2g", se) : \
           "line not resolved (too few converged G_0)") . \
          (finite(s0) ? "\nthrough 0: G_0 = s_0 (Z_0 − Z_{iso}),  s_0 = ".pm("%.3g", s0, "%.2g", s0e) : "") font f14
plot F using 1:($5 == 1 ? $2 : NaN):3 with yerrorbars lt 1 title "in the line", \
     '' using 1:($5 == 1 ? NaN : inside($2)):3 with yerrorbars lt 2 pt 4 title (nnl > 0 ? "not in the line" : ""), \
     '' using 1:($5 == 1 ? NaN : atedge($2)) with points lt 2 pt 10 ps 1.6 \
        title (nout > 0 ? sprintf("%d not in the line, off the range", nout) : ""), \
     (finite(s) ? c + s * x : NaN) with lines lw 2 lc rgb 'black' title "fit G_0 = c + s (Z_0 − Z_{iso})", \
     (finite(s0) ? s0 * x : NaN) with lines lw 2 dt 2 lc rgb '#009E73' \
       title "through 0: G_0 = s_0 (Z_0 − Z_{iso})", \
     '' using 1:($4 == 0 ? $2 : NaN) with points pt 6 ps 2.2 lw 2 lc rgb 'black' \
       title (nmu0 > 0 ? "μ = 0 (frictionless)" : "")
