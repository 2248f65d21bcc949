# Fig. 3: G against phi at one mu, one series per gamma0, log y; the dashed vertical line is
# phi_c of the sample (the mean if the manifest gives several find_phic artifacts).
# Data: datadir/G.dat, one block per gamma0 (first line the title), columns:
#   phi G G_loss gamma0 mu key
# datadir/phic.dat, one row per find_phic artifact: phi_c Z0 mu key
# G <= 0 cannot sit on the log axis: counted in the key and marked on the bottom axis (style.gp).
load scriptdir.'/style.gp'
@logy
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using 1:(lpos($2)) nooutput name "V"
if (!exists("V_records")) { set xrange [0.8:0.9]; set yrange [1e-4:1]; @nodata }
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
@cutaxis
stats datadir.'/phic.dat' using 1 nooutput name "PC"
if (exists("PC_mean") && finite(PC_mean)) {
  set arrow 1 from PC_mean, graph 0 to PC_mean, graph 1 nohead dt 2 lw 1.5 lc rgb 'black' back
  set label 1 "φ_c" at PC_mean, graph 0.93 offset 0.6, 0 left
  # phi_c may lie left of every state shown: widen the x range to hold it.
  if (exists("V_records")) {
    lo = V_min_x < PC_min ? V_min_x : PC_min
    hi = V_max_x > PC_max ? V_max_x : PC_max
    set xrange [lo - 0.05 * (hi - lo) : hi + 0.05 * (hi - lo)]
  }
}

set xlabel "packing fraction φ"
set ylabel "storage modulus G / k_n"
set key bottom right
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with linespoints lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using 1:(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G")
