# a zero inlier threshold
epipoles:
  ransac_threshold_px: 0
