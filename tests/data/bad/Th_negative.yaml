# T_h must be in (0, pi/2)
controller:
  Th_rad: -0.03
