# NaN is refused
controller:
  kc: 0.4
  kt: .nan
