# larger than 2^64 - 1
sim:
  seed: 18446744073709551616
