# Fig. S6: G0(mu) against the excess coordination number Z0 - Z_iso (Z_iso = 3, mu > 0), with
# fit_g0_dz's line G0 = c + s (Z0 - Z_iso) over the mu in the line (filled), the one line the
# report judges (proportional when c is within 0); mu whose G0 is not in the line are open. No
# line when the fit stored NaN (too few G0).
# Data: datadir/G0.dat, one row per mu: dZ G0 G0_error mu in_line converged
# datadir/line.dat, one row: slope slope_error intercept intercept_error r_squared n
load scriptdir.'/style.gp'
F = datadir.'/G0.dat'
stats F using 1:2 nooutput name "V"
if (!exists("V_records")) { set xrange [0:1]; set yrange [0:0.1]; @nodata } \
else {
  # the origin belongs in the figure: proportionality is a line through it
  set xrange [(V_min_x < 0 ? 1.1 * V_min_x : 0) : (V_max_x > 0 ? 1.1 * V_max_x : 0.1)]
  set yrange [(V_min_y < 0 ? 1.1 * V_min_y : 0) : (V_max_y > 0 ? 1.1 * V_max_y : 0.1)]
}
s = se = c = ce = NaN
stats datadir.'/line.dat' using (s = $1, se = $2, c = $3, ce = $4, 0) nooutput name "L"

set xlabel "Z_0 − Z_{iso}"
set ylabel "G_0 / k_n"
set key top left
set title (finite(s) ? sprintf("G_0 = c + s (Z_0 − Z_{iso}):  c = %.2g ± %.2g,  s = %.3g ± %.2g", c, ce, s, se) : \
           "line not resolved (too few converged G_0)") font f14
plot F using 1:($5 == 1 ? $2 : NaN):3 with yerrorbars lt 1 title "in the line", \
     '' using 1:($5 == 1 ? NaN : $2):3 with yerrorbars lt 2 pt 4 title "not in the line", \
     (finite(s) ? c + s * x : NaN) with lines lw 2 lc rgb 'black' title "fit G_0 = c + s (Z_0 − Z_{iso})"
