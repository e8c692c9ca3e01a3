# the control period must be positive
sim:
  dt_s: -0.01
