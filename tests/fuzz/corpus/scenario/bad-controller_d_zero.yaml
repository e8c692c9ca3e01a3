# the believed distance must be positive
controller:
  d_m: 0
