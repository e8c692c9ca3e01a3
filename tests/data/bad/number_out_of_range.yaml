# too large for a double
controller:
  d_m: 1e999
