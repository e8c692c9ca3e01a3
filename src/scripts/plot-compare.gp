# plot-compare.gp: several episervo runs on common axes, in the form of the paper's Figs. 2, 4,
# 5 and 6 (a: paths on the x-z plane; b: current and target epipoles). gnuplot 5.2 or later.
#
# Run by app::writeComparisonPlots (src/app/plots.cpp), which passes, with -e:
#   n_runs                 number of runs
#   LOG[i], LABEL[i]       arrays: each run's log.csv and its name in the legend
#   X0[i] Z0[i] PHI0[i]    arrays: each run's start pose [m, m, rad]
#   out_prefix             writes out_prefix_paths.{png,svg} and out_prefix_epipoles.{png,svg}
# and optionally (defaults in brackets):
#   SERIES[i]: CSV of the epipoles with log.csv's column names [LOG[i]] (episervo passes a
#   min/max envelope of long logs), tstride: its stride [stride],
#   formats ["png svg"], stride: the paths' stride [1], tmin tmax [autoscale], T_s [NaN: no t = T line],
#   xmin xmax zmin zmax [autoscale], arrow_len [1], path_w path_h [1000, 800],
#   path_margins ["80 320 50 60"], ecx_lim etx_lim [1e4]
# By hand, for example:
#   gnuplot -e "n_runs=2; array LOG[2]; LOG[1]='out/fig2_a/log.csv'; LOG[2]='out/fig2_b/log.csv';
#               array LABEL[2]; LABEL[1]='a'; LABEL[2]='b'; out_prefix='/tmp/fig2'" src/scripts/plot-compare.gp
# (without X0/Z0/PHI0 the start poses are read from the logs).

if (!exists("n_runs") || !exists("out_prefix")) {
  print "plot-compare.gp: set n_runs, LOG[1..n_runs], LABEL[1..n_runs] and out_prefix (see the header)"
  exit status 2
}
if (!exists("formats")) formats = "png svg"
if (!exists("stride")) stride = 1
if (!exists("T_s")) T_s = NaN
if (!exists("arrow_len")) arrow_len = 1.0
if (!exists("path_w")) path_w = 1000
if (!exists("path_h")) path_h = 800
if (!exists("path_margins")) path_margins = "80 320 50 60"
if (!exists("ecx_lim")) ecx_lim = 1e4
if (!exists("etx_lim")) etx_lim = 1e4

if (!exists("SERIES")) {
  array SERIES[n_runs]
  do for [i = 1:n_runs] { SERIES[i] = LOG[i] }
  tstride = stride
}
if (!exists("tstride")) tstride = 1

set datafile separator ','
if (!exists("X0")) {
  array X0[n_runs]; array Z0[n_runs]; array PHI0[n_runs]
  do for [i = 1:n_runs] {
    stats LOG[i] every ::0::0 using (X0[i] = column("x_m"), Z0[i] = column("z_m"), PHI0[i] = column("phi_rad"), 0) nooutput
  }
}
if (!exists("tmax")) {
  tmin = 1e308; tmax = -1e308
  do for [i = 1:n_runs] {
    stats LOG[i] using (column("t_s")) nooutput
    tmin = (STATS_min < tmin) ? STATS_min : tmin; tmax = (STATS_max > tmax) ? STATS_max : tmax
  }
}

# ---- look (as plot-run.gp)
font = "DejaVu Sans"
png_term = (strstrt(GPVAL_TERMINALS, " pngcairo ") > 0) ? "pngcairo" : "png"
term_cmd(fmt, w, h) = (fmt eq "svg") ? \
  sprintf("set terminal svg size %d,%d dynamic enhanced font '%s,12' linewidth 1.2 background rgb 'white'", w, h, font) : \
  (png_term eq "pngcairo") ? \
  sprintf("set terminal pngcairo size %d,%d enhanced font '%s,11' linewidth 1.2 background rgb 'white'", w, h, font) : \
  sprintf("set terminal png size %d,%d enhanced font '%s' 11 background rgb 'white'", w, h, font)
set encoding utf8

# One colour per run (Okabe-Ito), then the dash pattern changes every 8 runs.
palette_words = "#0072B2 #D55E00 #009E73 #CC79A7 #E69F00 #56B4E9 #000000 #F0E442"
color(i) = word(palette_words, (i - 1) % 8 + 1)
dash(i) = (i - 1) / 8 % 3 == 0 ? 1 : ((i - 1) / 8 % 3 == 1 ? 4 : 5)
c_target = "#000000"; c_T = "#777777"; c_baseline = "#999999"
deg(r) = r * 180.0 / pi
r3(a) = floor(a * 1000.0 + 0.5) / 1000.0 + 0.0
r2(a) = floor(a * 100.0 + 0.5) / 100.0 + 0.0
pose_text(x, z, p) = sprintf("(%g, %g, %g°)", r3(x), r3(z), r2(deg(p)))
T_shown = (T_s == T_s && T_s > tmin && T_s < tmax)
pm(i) = real(word(path_margins, i))

time_w = 1000; time_h = 700
time_left = 0.085; time_right = 0.75
panel_top(h) = 1.0 - 60.0 / h; panel_bottom(h) = 72.0 / h; panel_gap(h) = 14.0 / h
panel_h(n, h) = (panel_top(h) - panel_bottom(h) - (n - 1) * panel_gap(h)) / n
panel_t(i, n, h) = panel_top(h) - (i - 1) * (panel_h(n, h) + panel_gap(h))
panel_cmd(i, n, h) = sprintf("set tmargin at screen %g; set bmargin at screen %g; set key at screen %g, screen %g left top", \
  panel_t(i, n, h), panel_t(i, n, h) - panel_h(n, h), time_right + 0.015, panel_t(i, n, h))

do for [fmt in formats] {

  # ================================================================ paths on the x-z plane
  reset
  set datafile separator ','
  set encoding utf8
  set samples 2
  set style arrow 1 head filled size screen 0.014,22 linewidth 2.5
  eval term_cmd(fmt, path_w, path_h)
  set output out_prefix . '_paths.' . fmt
  set size ratio -1
  set lmargin at screen pm(1) / path_w
  set rmargin at screen 1.0 - pm(2) / path_w
  set tmargin at screen 1.0 - pm(3) / path_h
  set bmargin at screen pm(4) / path_h
  if (exists("xmin")) { set xrange [xmin:xmax]; set yrange [zmin:zmax] }
  set xlabel "x [m]"; set ylabel "z [m]"
  set xtics out mirror; set ytics out mirror
  set grid xtics ytics linecolor rgb "#DDDDDD" linewidth 1 dashtype 1
  set title "Paths on the x–z plane"
  set key at screen 1.0 - pm(2) / path_w + 0.02, screen 1.0 - pm(3) / path_h top left Left reverse samplen 2.5 spacing 1.25 nobox noenhanced
  do for [i = 1:n_runs] {
    set arrow i from X0[i], Z0[i] to X0[i] - arrow_len * sin(PHI0[i]), Z0[i] + arrow_len * cos(PHI0[i]) arrowstyle 1 linecolor rgb color(i) front
  }
  set arrow n_runs + 1 from 0, 0 to 0, arrow_len arrowstyle 1 linecolor rgb c_target front
  plot for [i = 1:n_runs] LOG[i] every stride using (column("x_m")):(column("z_m")) \
           with lines linewidth 2 dashtype dash(i) linecolor rgb color(i) title LABEL[i] . " " . pose_text(X0[i], Z0[i], PHI0[i]), \
       for [i = 1:n_runs] '+' every ::0::0 using (X0[i]):(Z0[i]) with points pointtype 7 pointsize 1.4 linecolor rgb color(i) notitle, \
       '+' every ::0::0 using (0):(0) with points pointtype 4 pointsize 2.0 linewidth 2 linecolor rgb c_target title "target (0, 0, 0°)", \
       keyentry with points pointtype 7 pointsize 1.4 linecolor rgb "#555555" title "start, heading"
  unset output

  # ================================================================ epipoles against time
  reset
  set datafile separator ','
  set encoding utf8
  set border 3
  set xtics out nomirror; set ytics out nomirror
  set grid xtics ytics linecolor rgb "#DDDDDD" linewidth 1 dashtype 1
  set lmargin at screen time_left; set rmargin at screen time_right
  set xrange [tmin:tmax]
  set offsets 0, 0, graph 0.06, graph 0.06
  set key vertical Left reverse samplen 2.5 spacing 1.2 nobox
  if (T_shown) { set arrow 100 from T_s, graph 0 to T_s, graph 1 nohead dashtype 3 linewidth 1.2 linecolor rgb c_T back }
  eval term_cmd(fmt, time_w, time_h)
  set output out_prefix . '_epipoles.' . fmt
  set multiplot title "Current and target epipoles"
    eval panel_cmd(1, 2, time_h)
    set xlabel ""; set format x ""
    set ylabel "e_{cx} [px]"
    set yrange [-ecx_lim < * : * < ecx_lim]
    plot for [i = 1:n_runs] SERIES[i] every tstride using (column("t_s")):(column("ecx_ref_px")) \
             with lines linewidth 1.2 dashtype 2 linecolor rgb color(i) notitle, \
         for [i = 1:n_runs] SERIES[i] every tstride using (column("t_s")):(column("ecx_px")) \
             with lines linewidth 2 dashtype dash(i) linecolor rgb color(i) title LABEL[i] noenhanced, \
         keyentry with lines linewidth 1.2 dashtype 2 linecolor rgb "#000000" title "references (18), dashed", \
         keyentry with lines dashtype 3 linewidth 1.2 linecolor rgb c_T title (T_shown ? sprintf("t = T = %g s", T_s) : "")
    eval panel_cmd(2, 2, time_h)
    set xlabel "t [s]"; set format x "%g"
    set ylabel "e_{tx} [px]"
    set yrange [-etx_lim < * : * < etx_lim]
    plot for [i = 1:n_runs] SERIES[i] every tstride using (column("t_s")):(column("etx_ref_px")) \
             with lines linewidth 1.2 dashtype 2 linecolor rgb color(i) notitle, \
         for [i = 1:n_runs] SERIES[i] every tstride using (column("t_s")):(column("etx_px")) \
             with lines linewidth 2 dashtype dash(i) linecolor rgb color(i) notitle
  unset multiplot
  unset output
}
