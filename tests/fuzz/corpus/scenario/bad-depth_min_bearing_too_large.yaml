# the unobservability threshold is in (0, pi/2)
controller:
  depth_correction: true
  depth_min_bearing_rad: 1.6
