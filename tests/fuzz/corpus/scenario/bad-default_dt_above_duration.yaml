# the default dt (0.01 s) is longer than this run
sim:
  duration_s: 0.005
