# Fig. 5: G0(mu), the modulus at phi_c in the linear-response limit, against mu (log x), with
# its fit error; only the mu whose G_lin = G0 + A (phi - phi_c)^a fit converged.
# The open circle stands for the frictionless system at the origin: there G0 = 0, since
# G ~ (phi - phi_c)^(1/2) vanishes at phi_c. A log axis has no mu = 0, so it sits on the left
# edge at G0 = 0.
# Data: datadir/G0.dat, one row per mu of the fit_g0_dz artifact: mu G0 G0_error converged states
load scriptdir.'/style.gp'
@logx
F = datadir.'/G0.dat'
stats F using (lpos($1)):($4 == 1 ? $2 : NaN) nooutput name "V"
if (!exists("V_records")) { set xrange [1e-2:1]; set yrange [0:0.1]; @nodata } \
else { set yrange [0:*] }

set xlabel "friction coefficient μ"
set ylabel "G_0 / k_n"
set key top right
set label 2 "" at graph 0, first 0 point pt 6 ps 2.2 lw 2 lc rgb 'black' front
plot F using (pos($1)):($4 == 1 ? $2 : NaN):3 with yerrorbars lt 1 title "mu > 0", \
     '' using (pos($1)):($4 == 1 ? $2 : NaN) with lines lt 1 notitle, \
     NaN with points pt 6 ps 2.2 lw 2 lc rgb 'black' title "mu = 0 (frictionless)"
