# plot-cdf.gp: the empirical distribution (CDF) of one value per group, on a log x axis; for
# `episervo compare`: the final |x| of every trial, one curve per controller. gnuplot 5.2 or later.
#
# Run by app::writeCdfPlot (src/app/plots.cpp), which passes, with -e:
#   n_series               number of curves
#   DATA[i], LABEL[i]      arrays: each curve's file (comma-separated `value,fraction`, sorted by
#                          value, fraction = rank / trials) and its name in the legend
#   out_prefix             writes out_prefix.png and/or out_prefix.svg
#   formats ["png svg"], xlabel ["value"], title [""], xmin [1e-4], bound [NaN: no line]
# By hand: gnuplot -e "n_series=1; array DATA[1]; DATA[1]='a.csv'; array LABEL[1]; LABEL[1]='smc';
#                      out_prefix='/tmp/cdf'" src/scripts/plot-cdf.gp

if (!exists("n_series") || !exists("out_prefix")) {
  print "plot-cdf.gp: set n_series, DATA[1..n_series], LABEL[1..n_series] and out_prefix (see the header)"
  exit status 2
}
if (!exists("formats")) formats = "png svg"
if (!exists("xlabel")) xlabel = "value"
if (!exists("title")) title = ""
if (!exists("xmin")) xmin = 1e-4
if (!exists("bound")) bound = NaN

font = "DejaVu Sans"
png_term = (strstrt(GPVAL_TERMINALS, " pngcairo ") > 0) ? "pngcairo" : "png"
term_cmd(fmt) = (fmt eq "svg") ? \
  sprintf("set terminal svg size 900,600 dynamic enhanced font '%s,12' linewidth 1.2 background rgb 'white'", font) : \
  (png_term eq "pngcairo") ? \
  sprintf("set terminal pngcairo size 900,600 enhanced font '%s,11' linewidth 1.2 background rgb 'white'", font) : \
  sprintf("set terminal png size 900,600 enhanced font '%s' 11 background rgb 'white'", font)
set encoding utf8
palette_words = "#0072B2 #D55E00 #009E73 #CC79A7 #E69F00 #56B4E9 #000000 #F0E442"
color(i) = word(palette_words, (i - 1) % 8 + 1)

set datafile separator ','
set logscale x
set xrange [xmin:*]
set yrange [0:1.02]
set xlabel xlabel
set ylabel "fraction of the trials at or below"
set grid xtics ytics mxtics lc rgb "#dddddd"
set key left top
set title title noenhanced
if (bound == bound) set arrow from bound, graph 0 to bound, graph 1 nohead dt 2 lc rgb "#777777"

do for [f = 1:words(formats)] {
  fmt = word(formats, f)
  eval term_cmd(fmt)
  set output out_prefix . "." . fmt
  plot for [i = 1:n_series] DATA[i] using (($1 < xmin) ? xmin : $1):2 with steps lw 2 lc rgb color(i) \
       title LABEL[i] noenhanced
  set output
}
