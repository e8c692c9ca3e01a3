# a string where a number is expected
controller:
  kc: fast
