# kc given twice
controller:
  kc: 0.4
  kt: 0.6
  kc: 0.5
