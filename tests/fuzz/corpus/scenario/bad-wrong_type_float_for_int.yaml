# a float where an integer is expected
epipoles:
  min_points: 8.5
