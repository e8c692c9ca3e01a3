# T must be positive
controller:
  T_s: 0
