# dt larger than the run
sim:
  duration_s: 2
  dt_s: 5
