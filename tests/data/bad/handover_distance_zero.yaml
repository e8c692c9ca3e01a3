# a hand-over distance of zero (never hands over)
epipoles:
  handover_distance: 0
