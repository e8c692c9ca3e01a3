# T_h = pi/2 (the double nearest it) is outside (0, pi/2)
controller:
  Th_rad: 1.5707963267948966
