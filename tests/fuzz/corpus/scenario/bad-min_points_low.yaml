# at least 8 points
epipoles:
  min_points: 5
