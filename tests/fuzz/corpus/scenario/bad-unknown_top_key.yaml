# nothing like this exists
sim:
  dt_s: 0.01
frobnicate: 3
