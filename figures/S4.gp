# Fig. S4: G against phi at one (mu, gamma0) for two samples (initial configurations), log y;
# each sample's phi_c is a dashed vertical line in its colour.
# Data: datadir/G.dat, one block per sample in the manifest's order (first line the title),
#   columns: phi G G_loss sample mu gamma0 key
# datadir/phic.dat, one row per sample: sample phi_c Z0 key (NaN when not given)
# datadir/static.dat, one block per sample: phi G_static G_stuck status sample key, every saved
#   state in the range of the shears (solid: G_static, the limit gamma0, omega -> 0; SPEC §7)
load scriptdir.'/style.gp'
@logy
F = datadir.'/G.dat'
stats F using 0 nooutput name "B"
stats F using 1:(lpos($2)) nooutput name "V"
if (!exists("V_records")) { set xrange [0.8:0.9]; set yrange [1e-4:1]; @nodata }
array PC[B_blocks]
stats datadir.'/phic.dat' using 2 nooutput name "PS"
# a phi_c may lie left of every state shown: widen the x range to hold it.
if (exists("V_records") && exists("PS_min")) {
  lo = V_min_x < PS_min ? V_min_x : PS_min
  hi = V_max_x > PS_max ? V_max_x : PS_max
  set xrange [lo - 0.05 * (hi - lo) : hi + 0.05 * (hi - lo)]
}
do for [k = 1:B_blocks] { PC[k] = NaN }
stats datadir.'/phic.dat' using (k = int($1), (k >= 1 && k <= B_blocks ? PC[k] = $2 : 0), 0) \
  nooutput name "P"
do for [k = 1:B_blocks] {
  if (finite(PC[k])) {
    set arrow k from PC[k], graph 0 to PC[k], graph 1 nohead dt 2 lw 1.5 lt k back
  }
}

set xlabel "packing fraction φ"
set ylabel "storage modulus G / k_n"
set key bottom right
S = datadir.'/static.dat'
plot for [i=0:B_blocks-1] F index i using 1:(pos($2)) with points lt i+1 title columnheader(1), \
     for [i=0:B_blocks-1] S index i using 1:(pos($2)) with lines lw 1.5 lt i+1 title columnheader(1), \
     NaN with lines dt 2 lw 1.5 lc rgb 'black' title "phi_c of each sample"
