# Shared styling of every figure, loaded first by each figures/<product>.gp.
# render passes: scriptdir (this folder), datadir (the figure's tables), outfile, terminal
# ('pdf' or 'png'; 'svg' for tests/figures, whose text a test can read). Sizes are for one
# journal column.
# Font sizes in the scripts are given for the png (base 16) and scaled by fnt() for the pdf.
if (terminal eq 'pdf') {
  set terminal pdfcairo enhanced color size 4in,3in font "Helvetica,9" linewidth 1.2 pointscale 0.45
  fscale = 9.0 / 16
} else { if (terminal eq 'svg') {
  set terminal svg enhanced size 800,600 font "Helvetica,16" linewidth 2
  fscale = 1.0
} else {
  set terminal pngcairo enhanced color size 800,600 font "Helvetica,16" linewidth 2
  fscale = 1.0
} }
fnt(n) = sprintf(",%g", n * fscale)
f11 = fnt(11); f12 = fnt(12); f13 = fnt(13); f14 = fnt(14)
set output outfile
set encoding utf8

# Okabe-Ito colours (readable for colour-blind readers and in grey), one symbol per series.
set linetype 1 lc rgb '#0072B2' pt 7 ps 1.3 lw 1.5
set linetype 2 lc rgb '#D55E00' pt 5 ps 1.3 lw 1.5
set linetype 3 lc rgb '#009E73' pt 9 ps 1.5 lw 1.5
set linetype 4 lc rgb '#CC79A7' pt 13 ps 1.5 lw 1.5
set linetype 5 lc rgb '#E69F00' pt 11 ps 1.5 lw 1.5
set linetype 6 lc rgb '#56B4E9' pt 15 ps 1.5 lw 1.5
set linetype 7 lc rgb '#000000' pt 7 ps 1.3 lw 1.5
set linetype 8 lc rgb '#999999' pt 5 ps 1.3 lw 1.5
set linetype cycle 8
# open symbol of linetype k's filled one: pt + 1 for 5..15 (gnuplot's cairo symbols)
open(k) = (k - 1) % 8 + 1 == 1 || (k - 1) % 8 + 1 == 7 ? 6 : \
          (k - 1) % 8 + 1 == 2 || (k - 1) % 8 + 1 == 8 ? 4 : \
          (k - 1) % 8 + 1 == 3 ? 8 : (k - 1) % 8 + 1 == 4 ? 12 : (k - 1) % 8 + 1 == 5 ? 10 : 14

set border lw 1
set tics front
set mxtics default
set key samplen 2 spacing 1.1
# Series titles are enhanced text ("μ = 10^{-2}", "φ − φ_c"): the table builders write them so.
set key enhanced
set bars small
logfmt = "10^{%L}"   # tick labels of a log axis
set format x "%h"
set format y "%h"
# Linear axes: autoscale to the data, with a margin. Log axes (logy, logxy below) extend to whole
# decades instead, so that they always carry labelled ticks, and take no margin; the mu axis of
# logx (Figs. 5, S5, S7: mu = 0.01..1) is short, so it keeps a margin.
set autoscale fix
set offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08
logx = 'set logscale x; set format x logfmt; set autoscale xfix; set offsets graph 0.06, graph 0.06, graph 0.08, graph 0.08'
logy = 'set logscale y; set format y logfmt; set autoscale y; set offsets graph 0.05, graph 0.05, 0, 0'
logxy = 'set logscale xy; set format x logfmt; set format y logfmt; set autoscale xy; set offsets 0, 0, 0, 0'

# Values a log axis can show (NaN otherwise), and a finite test (NaN != NaN).
pos(v) = (v > 0 ? v : NaN)
lpos(v) = (v > 0 ? log10(v) : NaN)
finite(v) = (v == v && abs(v) < 1e300)

# No silent censoring: a finite value <= 0 has no place on a log axis, so it is counted in the key
# and marked at the bottom axis at its x, never dropped without a word. A script counts with
#   stats F using (cut($2)) nooutput name "CUT"; ncut = counted("CUT")
# adds the key line  NaN @cutmark title cutnote(ncut, "point", "G")  and the markers
#   F using (pos($1)):(cutat($2)) axes x1y2 @cutmark lt i+1 notitle
# on the y2 axis of @cutaxis (0 to 1: height 0.025 sits on the bottom axis).
cut(v) = (finite(v) && v <= 0) ? 1 : 0
cutat(v) = cut(v) ? 0.025 : NaN
counted(name) = exists(name.'_sum') ? int(value(name.'_sum')) : 0
cutnote(n, thing, q) = n > 0 ? sprintf("%d %s%s with %s ≤ 0 not drawn", n, thing, n == 1 ? "" : "s", q) : ""
cutmark = "with points pt 10 ps 1.6 lw 1.5"
cutaxis = 'set y2range [0:1]; unset y2tics'
# Keys with many entries, or over the data, go below the plot (beside it, gnuplot's estimate of
# enhanced text's width squeezes the plot).
keyout = 'set key outside below center vertical maxrows 3 Left reverse width -6 samplen 3 font f14'

# When a figure has nothing to show (a small preset), keep the axes and say so.
nodata = 'set label 99 "no data to plot" at graph 0.5, graph 0.5 center front'

# Linear axes of tiny numbers (strain, stress change ~ 1e-6) read best as a plain number times a
# power of ten given in the label: pow10(m) is the power of ten at or below |m|.
pow10(m) = (m > 0 ? 10**floor(log10(m) + 1e-9) : 1)
exp10(m) = (m > 0 ? int(floor(log10(m) + 1e-9)) : 0)

# A wider or taller canvas than one column (several panels, a key beside the plot): w and h scale
# the sizes above; `eval canvas(1.5, 1)` re-sets the terminal and the output (linetypes stay).
canvas(w, h) = terminal eq 'pdf' ? \
  sprintf("set terminal pdfcairo enhanced color size %.3fin,%.3fin font 'Helvetica,9' linewidth 1.2 pointscale 0.45; set output outfile", 4 * w, 3 * h) : \
  terminal eq 'svg' ? \
  sprintf("set terminal svg enhanced size %d,%d font 'Helvetica,16' linewidth 2; set output outfile", int(800 * w), int(600 * h)) : \
  sprintf("set terminal pngcairo enhanced color size %d,%d font 'Helvetica,16' linewidth 2; set output outfile", int(800 * w), int(600 * h))

# Log axes in whole decades that hold the data off the frame: the data's log10 range [l, h]
# padded by 5% of its span (at least 0.05 decade) and widened to whole decades (a point on a
# decade is never on the frame).
decpad(l, h) = (h - l) * 0.05 > 0.05 ? (h - l) * 0.05 : 0.05
declo(l, h) = 10**floor(l - decpad(l, h))
dechi(l, h) = 10**ceil(h + decpad(l, h))
