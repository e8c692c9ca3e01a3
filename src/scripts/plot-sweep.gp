# plot-sweep.gp: final error over the plane of initial poses, from an `episervo sweep` that
# varies robot.initial_pose (e.g. config/sweeps/poses_analytic.yaml). gnuplot 5.4 or later.
#
#   gnuplot -e "dir='out/poses_analytic'" src/scripts/plot-sweep.gp
#
# writes DIR/sweep_final_error.png: two panels over the initial (x, z), the target camera at
# (0, 0) and each start's heading as a short arrow; colour = final |x| [mm] (left) and final
# |z| [m] (right; the depth is not controlled by the law, Section V, zero dynamics (19));
# trials that failed the sweep's criterion are circled in red.
#
# Settings (all optional but dir):
#   dir          sweep output directory holding trials.csv
#   out          the PNG to write                                  [dir/sweep_final_error.png]
#   title_text   title                                             [dir]
#   arrow_len    length of the heading arrows [m]                  [0.7]

if (!exists("dir")) { print "usage: gnuplot -e \"dir='out/SWEEP'\" plot-sweep.gp"; exit status 2 }
if (!exists("out")) out = dir."/sweep_final_error.png"
if (!exists("title_text")) title_text = dir
if (!exists("arrow_len")) arrow_len = 0.7
csv = dir."/trials.csv"

set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1200,720 font "sans,11"
set output out

X0 = "robot.initial_pose.x_m"; Z0 = "robot.initial_pose.z_m"; PHI0 = "robot.initial_pose.phi_deg"
ok(c) = strcol("converged") eq "true"
# eq. (4): the heading phi points along (-sin phi, cos phi) in the x-z plane
dx(c) = -arrow_len * sin(column(PHI0) * pi / 180)
dz(c) = arrow_len * cos(column(PHI0) * pi / 180)

set multiplot layout 1,2 title title_text font "sans,13"
set size ratio -1
set xlabel "initial x [m]"
set ylabel "initial z [m]"
set grid lc rgb "#dddddd"
set key top left box opaque
set offsets graph 0.04, graph 0.04, graph 0.02, graph 0.02
set palette defined (0 "#1a9850", 0.5 "#fee08b", 1 "#d73027")

set title "final |x| [mm]  (criterion: see summary.json)"
set cblabel "final |x| [mm]"
set cbrange [0:*]
plot csv using (column(X0)):(column(Z0)):(dx(0)):(dz(0)) with vectors nohead lc rgb "#999999" notitle, \
     "" using (column(X0)):(column(Z0)):(1000 * abs(column("final_x_m"))) with points pt 7 ps 1.1 lc palette title "start", \
     "" using (column(X0)):(ok(0) ? NaN : column(Z0)) with points pt 6 ps 2 lw 2 lc rgb "red" title "failed", \
     "+" using (0):(0) every ::0::0 with points pt 5 ps 1.5 lc rgb "black" title "target (0, 0)"

set title "final |z| [m]  (depth left: not controlled, zero dynamics)"
set cblabel "final |z| [m]"
plot csv using (column(X0)):(column(Z0)):(dx(0)):(dz(0)) with vectors nohead lc rgb "#999999" notitle, \
     "" using (column(X0)):(column(Z0)):(abs(column("final_z_m"))) with points pt 7 ps 1.1 lc palette title "start", \
     "" using (column(X0)):(ok(0) ? NaN : column(Z0)) with points pt 6 ps 2 lw 2 lc rgb "red" title "failed", \
     "+" using (0):(0) every ::0::0 with points pt 5 ps 1.5 lc rgb "black" title "target (0, 0)"
unset multiplot
set output
print "wrote ".out
