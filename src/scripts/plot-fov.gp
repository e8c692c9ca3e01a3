# plot-fov.gp: keeping the scene in view (README, "Keeping the scene in view"). Several runs of one
# start on common axes: (a) the x-z plane with the scene's landmarks, the paths and the camera's field
# of view (a wedge of +-atan(W / 2 / alpha)) at a few instants; (b) the landmarks in view (log.csv's
# `visible`) against time; (c) e_cx at the true pose (`ecx_true_px`) against time with the bound on
# |e_cx| and the image border. gnuplot 5.2 or later.
#
# Pass with -e:
#   n_runs; LOG[i], LABEL[i]   arrays: each run's log.csv and its name in the legend
#   landmarks                  CSV file of the scene's landmarks, two columns x_m,z_m, no header
#   out_prefix                 writes out_prefix.png (and .svg with formats = "png svg")
# optionally (defaults in brackets): dashes [all "1"]: one gnuplot dashtype per run, e.g. "1 2" (a run drawn
#   dashed over a solid one shows both where the paths coincide), formats ["png"], half_fov_deg [28.07: 320 px at 600 px],
#   wedge_t ["0 4 10 30"]: instants of the wedges [s], wedge_len [4 m], ecx_bound [280 px],
#   image_half [320 px], min_points [8], xmin xmax zmin zmax [-9, 9, -14, 21]
# For example (README, "Keeping the scene in view", the figure config/figures/fov_paths.png):
#   gnuplot -e "n_runs=2; array LOG[2]; LOG[1]='out/a/log.csv'; LOG[2]='out/b/log.csv'; array LABEL[2];
#               LABEL[1]='FOV-aware'; LABEL[2]='paper'; landmarks='/tmp/room.csv'; out_prefix='/tmp/fov'" \
#           src/scripts/plot-fov.gp

if (!exists("n_runs") || !exists("out_prefix") || !exists("landmarks")) {
  print "plot-fov.gp: set n_runs, LOG[1..n_runs], LABEL[1..n_runs], landmarks and out_prefix (see the header)"
  exit status 2
}
if (!exists("formats")) formats = "png"
if (!exists("half_fov_deg")) half_fov_deg = 28.0725
if (!exists("wedge_t")) wedge_t = "0 4 10 30"
if (!exists("wedge_len")) wedge_len = 4.0
if (!exists("ecx_bound")) ecx_bound = 280.0
if (!exists("image_half")) image_half = 320.0
if (!exists("min_points")) min_points = 8
if (!exists("xmin")) { xmin = -9; xmax = 9; zmin = -14; zmax = 21 }

font = "DejaVu Sans"
png_term = (strstrt(GPVAL_TERMINALS, " pngcairo ") > 0) ? "pngcairo" : "png"
W = 1500; H = 900
term_cmd(fmt) = (fmt eq "svg") ? \
  sprintf("set terminal svg size %d,%d dynamic enhanced font '%s,12' linewidth 1.2 background rgb 'white'", W, H, font) : \
  (png_term eq "pngcairo") ? \
  sprintf("set terminal pngcairo size %d,%d enhanced font '%s,11' linewidth 1.2 background rgb 'white'", W, H, font) : \
  sprintf("set terminal png size %d,%d enhanced font '%s' 11 background rgb 'white'", W, H, font)
palette_words = "#0072B2 #D55E00 #009E73 #CC79A7 #E69F00 #56B4E9 #000000"
color(i) = word(palette_words, (i - 1) % 7 + 1)
# The wedges in lighter tints of the runs' colours (half-way to white): the full colours are the paths'.
light_words = "#80B9D9 #EAAF80 #80CFB9 #E6BCD3 #F3D080 #ABDAF4 #808080"
light(i) = word(light_words, (i - 1) % 7 + 1)
if (!exists("dashes")) dashes = ""
dash(i) = (i <= words(dashes)) ? int(word(dashes, i)) : 1
h = half_fov_deg * pi / 180.0

set datafile separator ','
array X0[n_runs]; array Z0[n_runs]; array PHI0[n_runs]; array DT[n_runs]
do for [i = 1:n_runs] {
  stats LOG[i] every ::0::0 using (X0[i] = column("x_m"), Z0[i] = column("z_m"), PHI0[i] = column("phi_rad"), 0) nooutput
  stats LOG[i] every ::1::1 using (DT[i] = column("t_s"), 0) nooutput
}

do for [fmt in formats] {
  reset
  set encoding utf8
  eval term_cmd(fmt)
  set output out_prefix . '.' . fmt
  set multiplot title sprintf("Start (%g, %g, %g°): keeping the scene in view", \
      floor(X0[1] * 100 + 0.5) / 100.0, floor(Z0[1] * 100 + 0.5) / 100.0, floor(PHI0[1] * 1800 / pi + 0.5) / 10.0)

  # ---- (a) the x-z plane
  set datafile separator ','
  set size ratio -1
  set lmargin at screen 0.055; set rmargin at screen 0.375; set tmargin at screen 0.93; set bmargin at screen 0.07
  set xrange [xmin:xmax]; set yrange [zmin:zmax]
  set xlabel "x [m]"; set ylabel "z [m]"
  set xtics out mirror; set ytics out mirror
  set grid xtics ytics linecolor rgb "#E5E5E5" linewidth 1 dashtype 1
  set title "(a) paths, scene, field of view at t = " . wedge_t . " s"
  set key at screen 0.38, screen 0.62 top left Left reverse samplen 2.5 spacing 1.3 nobox noenhanced
  n_arrows = 0
  do for [i = 1:n_runs] {
    do for [tw in wedge_t] {
      k = int(real(tw) / DT[i] + 0.5)
      wx = NaN; wz = NaN; wp = NaN
      stats LOG[i] every ::k::k using (wx = column("x_m"), wz = column("z_m"), wp = column("phi_rad"), 0) nooutput
      if (wx == wx && (i == 1 || k > 0)) {  # the start is common: its wedge once
        n_arrows = n_arrows + 2
        set arrow n_arrows - 1 from wx, wz to wx - wedge_len * sin(wp - h), wz + wedge_len * cos(wp - h) nohead \
            linewidth 1 dashtype 2 linecolor rgb light(i) back
        set arrow n_arrows from wx, wz to wx - wedge_len * sin(wp + h), wz + wedge_len * cos(wp + h) nohead \
            linewidth 1 dashtype 2 linecolor rgb light(i) back
      }
    }
  }
  plot landmarks using 1:2 with points pointtype 7 pointsize 0.5 linecolor rgb "#888888" title "landmarks of the scene", \
       for [i = 1:n_runs] LOG[i] using (column("x_m")):(column("z_m")) every 10 with lines linewidth 2.2 dashtype dash(i) linecolor rgb color(i) \
           title LABEL[i], \
       for [i = 1:n_runs] '+' every ::0::0 using (X0[i]):(Z0[i]) with points pointtype 7 pointsize 1.3 \
           linecolor rgb color(i) notitle, \
       '+' every ::0::0 using (0):(0) with points pointtype 4 pointsize 2.0 linewidth 2 linecolor rgb "#000000" \
           title "target (0, 0, 0°)", \
       keyentry with lines dashtype 2 linewidth 1 linecolor rgb "#555555" title "field of view (dashed wedges)"
  unset arrow

  # ---- (b) landmarks in view
  set size noratio
  set lmargin at screen 0.64; set rmargin at screen 0.98; set tmargin at screen 0.93; set bmargin at screen 0.55
  set autoscale x; set xrange [0:*]; set yrange [0:*]
  set xlabel ""; set ylabel "landmarks in view"
  set title "(b) landmarks of the target image inside the current image (column visible)" noenhanced
  unset key
  set arrow 1 from graph 0, first min_points to graph 1, first min_points nohead dashtype 3 linecolor rgb "#000000"
  set label 1 sprintf("epipoles.min_points = %d", min_points) at graph 0.02, first min_points offset 0, 0.6 \
      font ",9" noenhanced
  plot for [i = 1:n_runs] LOG[i] using (column("t_s")):(column("visible")) every 10 with lines linewidth 2 \
           dashtype dash(i) linecolor rgb color(i) notitle
  unset arrow; unset label

  # ---- (c) e_cx against time
  set lmargin at screen 0.64; set rmargin at screen 0.98; set tmargin at screen 0.47; set bmargin at screen 0.07
  set xlabel "t [s]"; set ylabel "e_{cx} at the true pose [px]"
  set yrange [-700:700]
  set title "(c) the target centre in the image: e_{cx}, the bound and the image border"
  set key default
  set key bottom right Left reverse samplen 2 nobox noenhanced
  plot for [i = 1:n_runs] LOG[i] using (column("t_s")):(column("ecx_true_px")) every 10 with lines linewidth 2 \
           dashtype dash(i) linecolor rgb color(i) notitle, \
       for [s in "-1 1"] (real(s) * ecx_bound) with lines dashtype 2 linewidth 1.2 linecolor rgb "#000000" \
           title (s eq "1" ? sprintf("bound ±%g px", ecx_bound) : ""), \
       for [s in "-1 1"] (real(s) * image_half) with lines dashtype 3 linewidth 1.2 linecolor rgb "#777777" \
           title (s eq "1" ? sprintf("image border ±%g px", image_half) : "")
  unset multiplot
  unset output
}
