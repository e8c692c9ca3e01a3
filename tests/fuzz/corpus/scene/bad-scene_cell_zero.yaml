# a zero pattern period
ground:
  texture: {pattern: checker, cell_m: 0}
