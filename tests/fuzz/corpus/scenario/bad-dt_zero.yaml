# the control period must be positive
sim:
  duration_s: 10
  dt_s: 0
