# the seed is a non-negative integer
sim:
  seed: -1
