# a burst of outliers only, every point replaced, is refused
epipoles:
  source: estimated
faults:
  outlier_burst_ratio: 1
