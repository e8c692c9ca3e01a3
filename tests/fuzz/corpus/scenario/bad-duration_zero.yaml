# a run of no time
sim:
  duration_s: 0
