# Fig. 5: G0(mu), the modulus at phi_c in the linear-response limit, against mu (log x), with
# its fit error, for the mu whose G_lin = G0 + A (phi - phi_c)^a fit converged. The y axis is
# linear and holds every converged G0 with its bar, negative ones too, and G0 = 0 (dotted).
# A mu whose fit did not converge is an x on the bottom axis, and the key names it.
# The open circle stands for the frictionless system at the origin: there G0 = 0, since
# G ~ (phi - phi_c)^(1/2) vanishes at phi_c. A log axis has no mu = 0: the axis is broken (//)
# left of the smallest mu, and mu = 0 has its own place inside the frame left of the break,
# labelled 0, never on the frame.
# Data: datadir/G0.dat, one row per mu of the fit_g0_dz artifact: mu G0 G0_error converged states
load scriptdir.'/style.gp'
@logx
F = datadir.'/G0.dat'
stats F using (lpos($1)):($4 == 1 ? $2 : NaN) nooutput name "V"
# the bars' ends (an unknown error counts as none)
err(e) = finite(e) ? e : 0
stats F using ($4 == 1 && finite($2) ? $2 - err($3) : NaN) nooutput name "LO"
stats F using ($4 == 1 && finite($2) ? $2 + err($3) : NaN) nooutput name "HI"
if (!exists("V_records")) { set xrange [1e-2:1]; set yrange [0:0.1]; @nodata } \
else {
  lo = LO_min < 0 ? LO_min : 0
  hi = HI_max > 0 ? HI_max : 0
  if (hi <= lo) { hi = lo + 0.1 }
  set yrange [lo - 0.08 * (hi - lo) : hi + 0.3 * (hi - lo)]   # headroom for the key
}
# the mu whose fit did not converge, for the key
nc = ""
stats F using ($4 == 1 || !(pos($1) > 0) ? 0 : (nc = nc . (nc eq "" ? "" : ", ") . gprintf("%g", $1), 0)) \
  nooutput name "NC"
@cutaxis
# the x range: the mu > 0 in whole-decade ticks, and 0.6 decade left of the smallest for mu = 0
l0 = exists("V_records") ? V_min_x : -2
h0 = exists("V_records") ? V_max_x : 0
x0 = 10**(l0 - 0.42)
set xrange [10**(l0 - 0.6) : 10**(h0 + 0.12 * (h0 - l0 > 1 ? h0 - l0 : 1))]
set xtics () nomirror
do for [d=ceil(l0 - 0.1):floor(h0 + 0.2)] { set xtics add (sprintf("10^{%d}", d) 10**d) }
set xtics add ("0" x0)
set mxtics 1
# the break: two slanted strokes across the bottom and top axes
xb = 10**(l0 - 0.22); xbw = 10**0.025
do for [j=0:1] {
  set arrow 10 + 2 * j from first xb / xbw, graph j - 0.02 to first xb, graph j + 0.02 nohead lw 1.5 front
  set arrow 11 + 2 * j from first xb, graph j - 0.02 to first xb * xbw, graph j + 0.02 nohead lw 1.5 front
}

set xlabel "friction coefficient μ"
set ylabel "G_0 / k_n"
set key top right
set label 2 "" at first x0, first 0 point pt 6 ps 2.2 lw 2 lc rgb 'black' front
plot 0 with lines dt 3 lw 1 lc rgb '#999999' notitle, \
     F using (pos($1)):($4 == 1 ? $2 : NaN):3 with yerrorbars lt 1 title "μ > 0", \
     '' using (pos($1)):($4 == 1 ? $2 : NaN) with lines lt 1 notitle, \
     NaN with points pt 6 ps 2.2 lw 2 lc rgb 'black' title "μ = 0 (frictionless)", \
     F using (pos($1)):($4 == 1 ? NaN : 0.025) axes x1y2 with points pt 2 ps 1.6 lw 2 \
       lc rgb '#D55E00' title (nc eq "" ? "" : "fit not converged: μ = " . nc)
