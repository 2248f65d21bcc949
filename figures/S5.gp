# Fig. S5: the jamming point phi_c against mu (log x): the mean over the samples (find_phic
# artifacts) with bars from the smallest to the largest sample, and each sample (small open
# symbols). mu = 0 cannot sit on a log axis: its mean is the dotted horizontal line. The means are
# joined by a line only when there are three mu > 0 or more (two points make no trend).
# Data: datadir/phi_c.dat, one row per mu: mu mean min max std_error samples
# datadir/samples.dat, one row per find_phic artifact: mu phi_c key
load scriptdir.'/style.gp'
@logx
F = datadir.'/phi_c.dat'
stats F using (lpos($1)):2 nooutput name "V"
if (!exists("V_records")) { set xrange [1e-2:1]; set yrange [0.8:0.85]; @nodata }
stats F using ($1 == 0 ? $2 : NaN) nooutput name "FL"
fl = exists("FL_mean") ? FL_mean : NaN
nmu = exists("V_records") ? V_records : 0

set format y "%.3f"
set xlabel "friction coefficient μ"
set ylabel "jamming point φ_c"
set key top right
plot F using (pos($1)):2:3:4 with yerrorbars lt 1 title "sample mean (bars: min to max)", \
     '' using (pos($1)):(nmu >= 3 ? $2 : NaN) with lines lt 1 notitle, \
     datadir.'/samples.dat' using (pos($1)):2 with points pt 6 ps 0.8 lc rgb '#999999' \
       title "samples", \
     fl with lines dt 3 lw 2 lc rgb 'black' title (finite(fl) ? "μ = 0 (frictionless)" : "")
