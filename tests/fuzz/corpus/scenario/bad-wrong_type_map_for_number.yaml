# a map where a number is expected
sim:
  dt_s: {value: 0.01}
