# plot-seeds.gp: final error over seeds, from src/scripts/noise-seeds.py. gnuplot 5.4 or later.
#
#   gnuplot -e "dir='out/noise_seeds'" src/scripts/plot-seeds.gp
#
# writes DIR/noise_seeds.png: three panels against the seed, one line per start: final |x| [cm] and
# final |phi| [deg] without (hollow) and with (filled) depth correction, final |z| [cm] with depth
# correction; the issue's bounds (3 cm, 0.5 deg, 15 cm) dashed.
#
# Settings (all optional but dir):
#   dir          noise-seeds.py output directory holding finals.csv
#   out          the PNG to write                       [dir/noise_seeds.png]
#   title_text   title                                  [final error over seeds]

if (!exists("dir")) { print "usage: gnuplot -e \"dir='out/noise_seeds'\" plot-seeds.gp"; exit status 2 }
if (!exists("out")) out = dir."/noise_seeds.png"
if (!exists("title_text")) title_text = "final error over seeds"
csv = dir."/finals.csv"

set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1500,480 font "sans,11"
set output out

poses = "fig2_a fig2_b fig2_c fig6_noise"
labels = "'(-3, -8, -30 deg)' '(-4, -14, 0 deg)' '(7, -18, 9 deg)' '(-7, -20, -12 deg)'"
colors = "#1b9e77 #d95f02 #7570b3 #e7298a"
sel(p, d, v) = (strcol("pose") eq p && column("depth_correction") == d) ? v : NaN

set multiplot layout 1,3 title title_text font "sans,13"
set grid lc rgb "#dddddd"
set xlabel "seed"
set xrange [0.5:*]
set xtics 1
set key top left box opaque font "sans,9"

set title "final |x| [cm]  (hollow: step 1 only, filled: depth correction)"
set yrange [0:*]
plot for [i=1:4] csv using "seed":(sel(word(poses, i), 0, 100 * abs(column("x_m")))) with linespoints pt 6 \
       lc rgb word(colors, i) title word(labels, i), \
     for [i=1:4] csv using "seed":(sel(word(poses, i), 1, 100 * abs(column("x_m")))) with linespoints pt 7 \
       lc rgb word(colors, i) notitle, \
     3 with lines dt 2 lw 2 lc rgb "black" title "bound 3 cm"

set title "final |phi| [deg]"
plot for [i=1:4] csv using "seed":(sel(word(poses, i), 0, abs(column("phi_deg")))) with linespoints pt 6 \
       lc rgb word(colors, i) notitle, \
     for [i=1:4] csv using "seed":(sel(word(poses, i), 1, abs(column("phi_deg")))) with linespoints pt 7 \
       lc rgb word(colors, i) notitle, \
     0.5 with lines dt 2 lw 2 lc rgb "black" title "bound 0.5 deg"

set title "final |z| [cm], depth correction"
plot for [i=1:4] csv using "seed":(sel(word(poses, i), 1, 100 * abs(column("z_m")))) with linespoints pt 7 \
       lc rgb word(colors, i) notitle, \
     15 with lines dt 2 lw 2 lc rgb "black" title "bound 15 cm"
unset multiplot
