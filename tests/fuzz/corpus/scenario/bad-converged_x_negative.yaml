# a negative convergence tolerance
sim:
  converged_x_m: -0.01
