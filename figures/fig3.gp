# Fig. 3: G against phi at one mu, one series per gamma0, log y: the full range (left) and, beside
# it, the onset zoomed to [phi_c - 5e-4, phi_c + 3e-3] (right); the dashed vertical line is phi_c
# of the sample (the mean if the manifest gives several find_phic artifacts), labelled above the
# frame, off the curves. One key below both panels.
# Without a phi_c the full range alone is drawn.
# Data: datadir/G.dat, one block per gamma0 (first line the title), columns:
#   phi G G_loss gamma0 mu key
# datadir/phic.dat, one row per find_phic artifact: phi_c Z0 mu key
# G <= 0 cannot sit on the log axis: counted in the key and marked on the bottom axis (style.gp).
load scriptdir.'/style.gp'
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using 1:(lpos($2)) nooutput name "V"
stats F using (cut($2)) nooutput name "CUT"
ncut = counted("CUT")
stats datadir.'/phic.dat' using 1 nooutput name "PC"
havepc = exists("PC_mean") && finite(PC_mean)
pc = havepc ? PC_mean : NaN
zlo = pc - 5e-4; zhi = pc + 3e-3
if (havepc) {
  # the G of the states shown in the zoom, for its own y range
  stats F using ($1 >= zlo && $1 <= zhi ? lpos($2) : NaN) nooutput name "Z"
}
if (havepc) { eval canvas(1.6, 1.15) } else { eval canvas(1, 1.15) }
@logy
@cutaxis
set xlabel "packing fraction φ"
set ylabel "storage modulus G / k_n"
if (!exists("V_records")) { set xrange [0.8:0.9]; set yrange [1e-4:1]; @nodata } \
else { set yrange [declo(V_min_y, V_max_y):dechi(V_min_y, V_max_y)] }
if (havepc) {
  set arrow 1 from pc, graph 0 to pc, graph 1 nohead dt 2 lw 1.5 lc rgb 'black' back
  # above the frame at the line: never on a curve
  set label 1 "φ_c" at pc, graph 1 offset 0, 0.8 center front
  # phi_c may lie left of every state shown: the x range holds it, with room for its label
  if (exists("V_records")) {
    lo = V_min_x < PC_min ? V_min_x : PC_min
    hi = V_max_x > PC_max ? V_max_x : PC_max
    set xrange [lo - 0.1 * (hi - lo) : hi + 0.05 * (hi - lo)]
  }
}
# the key below the panels, one line per gamma0 and the count of G <= 0
set bmargin at screen 0.25
set tmargin at screen 0.92
set key at screen 0.5, screen 0.01 center bottom vertical maxrows 2 Left reverse samplen 2 \
  width 2 font f14
if (havepc) {
  set multiplot
  set lmargin at screen 0.08
  set rmargin at screen 0.50
}
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with linespoints lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] F index i using 1:(cutat($2)) axes x1y2 @cutmark lt i+1 notitle, \
     NaN @cutmark lc rgb 'black' title cutnote(ncut, "point", "G")
if (havepc) {
  # the onset, zoomed
  unset key
  set lmargin at screen 0.59
  set rmargin at screen 0.96
  set ylabel "G / k_n"
  set xlabel "φ near φ_c (φ − φ_c from −5×10^{-4} to 3×10^{-3})"
  set xrange [zlo:zhi]
  set xtics 1e-3
  set mxtics 2
  set format x "%.4f"
    if (exists("Z_records")) { set yrange [declo(Z_min, Z_max):dechi(Z_min, Z_max)] }
  plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with linespoints lt i+1 notitle, \
       for [i=0:B_blocks-1] F index i using 1:(cutat($2)) axes x1y2 @cutmark lt i+1 notitle
  unset multiplot
}
