# a negative re-fit threshold
epipoles:
  refit_threshold_px: -1
