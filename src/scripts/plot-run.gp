# plot-run.gp: the figures of one episervo run, in the form of the paper's Figs. 2 and 3
# (Becerra & Sagues, Section VI). gnuplot 5.2 or later.
#
# Normally run by `episervo run SCENARIO.yaml --plots` (app::writeRunPlots, src/app/plots.cpp),
# which reads log.csv, writes law_intervals.dat and heading_marks.dat into the plots directory
# and passes every setting below with -e. By hand, only run_dir is required:
#
#   gnuplot -e "run_dir='out/fig2_c'" src/scripts/plot-run.gp
#
# writes out/fig2_c/plots/{path,epipoles,states,inputs}.{png,svg} after any run: the law shading
# comes from out/fig2_c/plots/law_intervals.dat when it exists, else from log.csv; the heading marks
# are drawn when heading_marks.dat exists (both written by episervo; by hand the ranges are
# autoscaled and the canvas of path.* is square). `episervo plot out/fig2_c` draws them all.
# Files written by hand into a run folder are not episervo's: a later `episervo run` or `episervo
# plot` into that folder refuses to replace them (README, "Output folders").
#
# Settings (all optional but run_dir):
#   run_dir        directory holding log.csv
#   plots_dir      where the figures go                            [run_dir/plots]
#   formats        "png svg", "png" or "svg"                        ["png svg"]
#   title_text     title of every figure                            [run_dir]
#   stride         path.*: plot every stride-th row of log.csv      [1]
#   series         CSV of the time plots (log.csv's column names)   [log.csv]
#                  (episervo passes a min/max envelope of long logs, so chattering survives thinning)
#   tstride        time plots: plot every tstride-th row of series  [stride]
#   tmin, tmax     time axis [s]                                    [from log.csv]
#   T_s            T of (18): a dotted line at t = T; NaN: none     [NaN]
#   n_intervals    rows of law_intervals.dat                        [counted; from log.csv without it]
#   heading_every  period of the heading marks [s] (legend only)    [NaN]
#   x0 z0 phi0     start pose [m, m, rad]; xf zf phif: final pose   [from log.csv]
#   xmin xmax zmin zmax   ranges of the x-z plot [m]                [autoscale]
#   arrow_len      length of the start/target heading arrows [m]   [1]
#   path_w path_h  canvas of path.* [px]                            [860, 800]
#   path_margins   "left right top bottom" margins of path.* [px]   ["80 320 50 60"]
#   ecx_lim etx_lim  bounds of the epipole axes' autoscale [px]     [1e4]
#   has_cmd show_v_cmd show_w_cmd  0/1: draw what the law asked (before the limits)  [0]
#   has_held       0/1: log has held_s; held_min_s: grey bands where held_s > this [s]  [from log.csv; 0.1]
#   v_lim w_lim    actuator limits [m/s, rad/s] (drawn with the asked command); NaN: none  [NaN]
#
# law_intervals.dat: `t_start_s t_end_s law` (whitespace), one interval a line, '#' comments.
# heading_marks.dat: `t_s,x_m,z_m,dx_m,dz_m` (commas), '#' comments.

if (!exists("run_dir")) {
  print "plot-run.gp: run_dir is not set; use: gnuplot -e \"run_dir='out/fig2_c'\" plot-run.gp"
  exit status 2
}
log = run_dir . '/log.csv'
if (!exists("plots_dir")) plots_dir = run_dir . '/plots'
if (!exists("formats")) formats = "png svg"
if (!exists("title_text")) title_text = run_dir
if (!exists("stride")) stride = 1
if (!exists("series")) series = log
if (!exists("tstride")) tstride = (series eq log) ? stride : 1
if (!exists("T_s")) T_s = NaN
if (!exists("heading_every")) heading_every = NaN
if (!exists("arrow_len")) arrow_len = 1.0
if (!exists("path_w")) path_w = 860
if (!exists("path_h")) path_h = 800
if (!exists("path_margins")) path_margins = "80 320 50 60"
if (!exists("ecx_lim")) ecx_lim = 1e4
if (!exists("held_min_s")) held_min_s = 0.1
if (!exists("has_held")) has_held = int(system("head -1 '" . log . "' | grep -c 'held_s' || true"))
if (!exists("etx_lim")) etx_lim = 1e4
if (!exists("has_cmd")) has_cmd = 0
if (!exists("show_v_cmd")) show_v_cmd = 0
if (!exists("show_w_cmd")) show_w_cmd = 0
if (!exists("v_lim")) v_lim = NaN
if (!exists("w_lim")) w_lim = NaN
intervals_file = plots_dir . '/law_intervals.dat'
marks_file = plots_dir . '/heading_marks.dat'
has_intervals_file = int(system("test -r '" . intervals_file . "' && echo 1 || echo 0"))
if (!exists("n_intervals") && has_intervals_file) n_intervals = int(system("grep -cv '^#' '" . intervals_file . "' || true"))
has_marks = int(system("grep -qv '^#' '" . marks_file . "' 2>/dev/null && echo 1 || echo 0"))
system("mkdir -p '" . plots_dir . "'")

set datafile separator ','
# Without law_intervals.dat (a run written without --plots): the intervals from log.csv itself,
# the maximal runs of rows under a law other than `decoupling` (counted, then read into arrays below).
intervals_from_log = !exists("n_intervals")
if (intervals_from_log) {
  n_intervals = 0; prev_law = "decoupling"
  stats log using (t_k = column("t_s"), law_k = strcol("law"), n_intervals = n_intervals + ((law_k ne "decoupling" && law_k ne prev_law) ? 1 : 0), prev_law = law_k, 0) nooutput
}
if (!exists("tmax")) {
  stats log using (column("t_s")) nooutput
  tmin = STATS_min; tmax = STATS_max
}
if (!exists("x0")) {
  stats log every ::0::0 using (x0 = column("x_m"), z0 = column("z_m"), phi0 = column("phi_rad"), 0) nooutput
}
if (!exists("xf")) {
  stats log using (xf = column("x_m"), zf = column("z_m"), phif = column("phi_rad"), 0) nooutput
}

# ---- the law intervals, into arrays
n_int = (n_intervals > 0) ? n_intervals : 1
array I0[n_int]; array I1[n_int]; array IK[n_int]
has_bounded = 0; has_terminal = 0; has_hold = 0; has_other = 0; other_name = ""
if (n_intervals > 0 && intervals_from_log) {
  i = 0; prev_law = "decoupling"; t_prev = NaN; dt_log = NaN
  stats log using (t_k = column("t_s"), law_k = strcol("law"), \
                   (dt_log != dt_log && t_prev == t_prev) ? (dt_log = t_k - t_prev) : 0, \
                   (law_k ne prev_law && prev_law ne "decoupling") ? (I1[i] = t_k) : 0, \
                   (law_k ne "decoupling" && law_k ne prev_law) ? (i = i + 1, I0[i] = t_k, IK[i] = law_k) : 0, \
                   prev_law = law_k, t_prev = t_k, 0) nooutput
  if (prev_law ne "decoupling") { I1[i] = t_prev + (dt_log == dt_log ? dt_log : 0) }
}
if (n_intervals > 0) {
  if (!intervals_from_log) {
    set datafile separator whitespace
    i = 0
    stats intervals_file using (i = i + 1, I0[i] = $1, I1[i] = $2, IK[i] = strcol(3), 0) nooutput
    set datafile separator ','
  }
  do for [j = 1:n_intervals] {
    if (IK[j] eq "bounded") { has_bounded = 1 }
    else { if (IK[j] eq "terminal") { has_terminal = 1 }
    else { if (IK[j] eq "hold") { has_hold = 1 }
    else { has_other = 1; if (strstrt(other_name, IK[j]) == 0) { other_name = other_name . (other_name eq "" ? "" : ", ") . IK[j] } } } }
  }
}

# ---- look
font = "DejaVu Sans"
png_term = (strstrt(GPVAL_TERMINALS, " pngcairo ") > 0) ? "pngcairo" : "png"
term_cmd(fmt, w, h) = (fmt eq "svg") ? \
  sprintf("set terminal svg size %d,%d dynamic enhanced font '%s,12' linewidth 1.2 background rgb 'white'", w, h, font) : \
  (png_term eq "pngcairo") ? \
  sprintf("set terminal pngcairo size %d,%d enhanced font '%s,11' linewidth 1.2 background rgb 'white'", w, h, font) : \
  sprintf("set terminal png size %d,%d enhanced font '%s' 11 background rgb 'white'", w, h, font)
set encoding utf8

c_path = "#0072B2"; c_ecx = "#0072B2"; c_etx = "#D55E00"; c_ref = "#000000"
c_x = "#0072B2"; c_z = "#009E73"; c_phi = "#CC79A7"; c_v = "#0072B2"; c_w = "#D55E00"
c_cmd = "#B0B0B0"; c_lim = "#555555"; c_T = "#777777"
c_bounded_line = "#E69F00"
c_bounded = "#F9D9A8"; c_terminal = "#FCEEDB"; c_hold = "#F4A3A3"; c_other = "#CFCFCF"
c_start = "#009E73"; c_target = "#000000"; c_final = "#D00000"; c_baseline = "#999999"

is_bounded(s) = (s eq "bounded" || s eq "terminal")
law_color(k) = (k eq "bounded") ? c_bounded : (k eq "terminal") ? c_terminal : (k eq "hold") ? c_hold : c_other
deg(r) = r * 180.0 / pi
r3(a) = floor(a * 1000.0 + 0.5) / 1000.0 + 0.0
r2(a) = floor(a * 100.0 + 0.5) / 100.0 + 0.0
pose_text(x, z, p) = sprintf("(%g, %g, %g°)", r3(x), r3(z), r2(deg(p)))
T_shown = (T_s == T_s && T_s > tmin && T_s < tmax)

# Time plots: n panels stacked, sharing the time axis; the keys in the right margin.
time_w = 1000
time_left = 0.085; time_right = 0.75
# panel_cmd(i, n, h): margins of panel i (1 at the top) of n on a canvas h px high, and its key
# just right of the plot, at the panel's top.
panel_top(h) = 1.0 - 60.0 / h; panel_bottom(h) = 72.0 / h; panel_gap(h) = 14.0 / h
panel_h(n, h) = (panel_top(h) - panel_bottom(h) - (n - 1) * panel_gap(h)) / n
panel_t(i, n, h) = panel_top(h) - (i - 1) * (panel_h(n, h) + panel_gap(h))
panel_cmd(i, n, h) = sprintf("set tmargin at screen %g; set bmargin at screen %g; set key at screen %g, screen %g left top", \
  panel_t(i, n, h), panel_t(i, n, h) - panel_h(n, h), time_right + 0.015, panel_t(i, n, h))

# The law shading and t = T: objects and an arrow shared by every panel of a time plot.
shading_on = "do for [j = 1:n_intervals] { set object j rect from I0[j], graph 0 to I1[j], graph 1 behind fillcolor rgb law_color(IK[j]) fillstyle solid 1.0 noborder }"
T_line = "if (T_shown) { set arrow 100 from T_s, graph 0 to T_s, graph 1 nohead dashtype 3 linewidth 1.2 linecolor rgb c_T back }"

# Plot elements that may be left out, as macros starting with a comma (an empty title
# also leaves a keyentry out).
KEY_LAW = ", keyentry with boxes fillstyle solid 1.0 border linecolor rgb '#C8C8C8' fillcolor rgb c_bounded title (has_bounded ? 'bounded law (15)' : '')" . \
          ", keyentry with boxes fillstyle solid 1.0 border linecolor rgb '#C8C8C8' fillcolor rgb c_terminal title (has_terminal ? 'terminal (v = 0)' : '')" . \
          ", keyentry with boxes fillstyle solid 1.0 border linecolor rgb '#C8C8C8' fillcolor rgb c_hold title (has_hold ? 'hold (no measurement)' : '')" . \
          ", keyentry with boxes fillstyle solid 1.0 border linecolor rgb '#C8C8C8' fillcolor rgb c_other title (has_other ? (other_name eq 'stop' ? 'stop (servo ended)' : other_name) : '')" . \
          ", keyentry with lines dashtype 3 linewidth 1.2 linecolor rgb c_T title (T_shown ? sprintf('t = T = %g s', T_s) : '')"
MARKS = has_marks ? ", marks_file using 2:3:4:5 with vectors head filled size screen 0.008,25 linewidth 1.5 linecolor rgb c_path title (heading_every == heading_every ? sprintf('heading every %g s', heading_every) : 'heading')" : ""
V_CMD = (has_cmd && show_v_cmd) ? "series every tstride using (column('t_s')):(column('v_cmd_mps')) with lines linewidth 1 linecolor rgb c_cmd title 'v asked by the law', " : ""
W_CMD = (has_cmd && show_w_cmd) ? "series every tstride using (column('t_s')):(column('w_cmd_radps')) with lines linewidth 1 linecolor rgb c_cmd title 'ω asked by the law', " : ""
V_LIM = (v_lim == v_lim && show_v_cmd) ? ", v_lim with lines dashtype 4 linewidth 1 linecolor rgb c_lim title 'actuator limit', -v_lim with lines dashtype 4 linewidth 1 linecolor rgb c_lim notitle" : ""
W_LIM = (w_lim == w_lim && show_w_cmd) ? ", w_lim with lines dashtype 4 linewidth 1 linecolor rgb c_lim title 'actuator limit', -w_lim with lines dashtype 4 linewidth 1 linecolor rgb c_lim notitle" : ""

pm(i) = real(word(path_margins, i))

do for [fmt in formats] {

  # ================================================================ path: the x-z plane (Fig. 2a)
  reset
  set datafile separator ','
  set encoding utf8
  set style arrow 1 head filled size screen 0.014,22 linewidth 2.5
  set samples 2
  eval term_cmd(fmt, path_w, path_h)
  set output plots_dir . '/path.' . fmt
  set size ratio -1
  set lmargin at screen pm(1) / path_w
  set rmargin at screen 1.0 - pm(2) / path_w
  set tmargin at screen 1.0 - pm(3) / path_h
  set bmargin at screen pm(4) / path_h
  if (exists("xmin")) { set xrange [xmin:xmax]; set yrange [zmin:zmax] }
  set xlabel "x [m]"; set ylabel "z [m]"
  set xtics out mirror; set ytics out mirror
  set grid xtics ytics linecolor rgb "#DDDDDD" linewidth 1 dashtype 1
  # the title, left-aligned on the canvas: a tall path leaves a narrow plot area
  set label 10 title_text at screen 12.0 / path_w, screen 1.0 - 22.0 / path_h left noenhanced front
  set key at screen 1.0 - pm(2) / path_w + 0.02, screen 1.0 - pm(3) / path_h top left Left reverse samplen 2.5 spacing 1.25 nobox
  # start: heading arrow and the baseline to the target (Fig. 4a); target: heading along +z
  set arrow 1 from x0, z0 to x0 - arrow_len * sin(phi0), z0 + arrow_len * cos(phi0) arrowstyle 1 linecolor rgb c_start front
  set arrow 2 from 0, 0 to 0, arrow_len arrowstyle 1 linecolor rgb c_target front
  set arrow 3 from x0, z0 to 0, 0 nohead dashtype 3 linewidth 1 linecolor rgb c_baseline back
  plot log every stride using (column("x_m")):(column("z_m")) with lines linewidth 2 linecolor rgb c_path title "path", \
       log every stride using (column("x_m")):(is_bounded(strcol("law")) ? column("z_m") : NaN) \
           with lines linewidth 4 linecolor rgb c_bounded_line title ((has_bounded || has_terminal) ? "bounded law (15)" : "") \
       @MARKS, \
       '+' every ::0::0 using (x0):(z0) with points pointtype 7 pointsize 1.6 linecolor rgb c_start \
           title "start " . pose_text(x0, z0, phi0), \
       '+' every ::0::0 using (0):(0) with points pointtype 4 pointsize 2.0 linewidth 2 linecolor rgb c_target \
           title "target (0, 0, 0°)", \
       '+' every ::0::0 using (xf):(zf) with points pointtype 2 pointsize 1.8 linewidth 2 linecolor rgb c_final \
           title "final " . pose_text(xf, zf, phif), \
       keyentry with lines dashtype 3 linewidth 1 linecolor rgb c_baseline title "baseline at the start"
  unset output

  # Common to the time plots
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
  set samples 2
  set style arrow 1 head filled size screen 0.014,22 linewidth 2.5
  eval shading_on
  eval T_line

  # ================================================================ epipoles (Fig. 2b)
  # Held values (held_s > held_min_s: not measured for longer than a few camera periods, e.g. on
  # rotation-only frames): a wide grey band over the curve, so a flat stretch is not read as a
  # frozen estimator. Logs without held_s (older versions) draw none.
  HELD_CX = has_held ? sprintf(', series every tstride using (column("t_s")):(column("held_s") > %g ? column("ecx_px") : NaN) with lines linewidth 6 linecolor rgb "#80999999" title "held (not measured)"', held_min_s) : ""
  HELD_TX = has_held ? sprintf(', series every tstride using (column("t_s")):(column("held_s") > %g ? column("etx_px") : NaN) with lines linewidth 6 linecolor rgb "#80999999" notitle', held_min_s) : ""
  eval term_cmd(fmt, time_w, 700)
  set output plots_dir . '/epipoles.' . fmt
  set multiplot title title_text noenhanced
    eval panel_cmd(1, 2, 700)
    set xlabel ""; set format x ""
    set ylabel "e_{cx} [px]"
    set yrange [-ecx_lim < * : * < ecx_lim]
    plot series every tstride using (column("t_s")):(column("ecx_px")) with lines linewidth 2 linecolor rgb c_ecx title "e_{cx}", \
         series every tstride using (column("t_s")):(column("ecx_ref_px")) with lines linewidth 1.5 dashtype 2 linecolor rgb c_ref title "e^d_{cx}, reference (18)" \
         @HELD_CX @KEY_LAW
    eval panel_cmd(2, 2, 700)
    set xlabel "t [s]"; set format x "%g"
    set ylabel "e_{tx} [px]"
    set yrange [-etx_lim < * : * < etx_lim]
    plot series every tstride using (column("t_s")):(column("etx_px")) with lines linewidth 2 linecolor rgb c_etx title "e_{tx}", \
         series every tstride using (column("t_s")):(column("etx_ref_px")) with lines linewidth 1.5 dashtype 2 linecolor rgb c_ref title "e^d_{tx}, reference (18)" \
         @HELD_TX
  unset multiplot
  unset output
  set autoscale y

  # ================================================================ states (Fig. 3a)
  eval term_cmd(fmt, time_w, 820)
  set output plots_dir . '/states.' . fmt
  set multiplot title title_text noenhanced
    eval panel_cmd(1, 3, 820)
    set xlabel ""; set format x ""
    set ylabel "x [m]"
    plot series every tstride using (column("t_s")):(column("x_m")) with lines linewidth 2 linecolor rgb c_x title "x" @KEY_LAW
    eval panel_cmd(2, 3, 820)
    set ylabel "z [m]"
    plot series every tstride using (column("t_s")):(column("z_m")) with lines linewidth 2 linecolor rgb c_z title "z"
    eval panel_cmd(3, 3, 820)
    set xlabel "t [s]"; set format x "%g"
    set ylabel "φ [deg]"
    plot series every tstride using (column("t_s")):(deg(column("phi_rad"))) with lines linewidth 2 linecolor rgb c_phi title "φ"
  unset multiplot
  unset output

  # ================================================================ inputs (Fig. 3b)
  eval term_cmd(fmt, time_w, 640)
  set output plots_dir . '/inputs.' . fmt
  set multiplot title title_text noenhanced
    eval panel_cmd(1, 2, 640)
    set xlabel ""; set format x ""
    set ylabel "v [m/s]"
    if (v_lim == v_lim && show_v_cmd) { set yrange [-2.5 * v_lim < * : * < 2.5 * v_lim] } else { set autoscale y }
    plot @V_CMD series every tstride using (column("t_s")):(column("v_mps")) with lines linewidth 1.5 linecolor rgb c_v title "v" \
         @V_LIM @KEY_LAW
    eval panel_cmd(2, 2, 640)
    set xlabel "t [s]"; set format x "%g"
    set ylabel "ω [rad/s]"
    if (w_lim == w_lim && show_w_cmd) { set yrange [-2.5 * w_lim < * : * < 2.5 * w_lim] } else { set autoscale y }
    plot @W_CMD series every tstride using (column("t_s")):(column("w_radps")) with lines linewidth 1.5 linecolor rgb c_w title "ω" \
         @W_LIM
  unset multiplot
  unset output
}
