# Th_rad with the wrong case
controller:
  th_rad: 0.03
