# a key with no value
controller:
  kc:
