# a zero resection threshold
epipoles:
  resection_threshold_px: 0
