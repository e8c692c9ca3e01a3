# a negative time constant for the epipoles' filter
epipoles:
  filter_tau_s: -0.3
