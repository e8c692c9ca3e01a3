# hexadecimal is not a number here
controller:
  kc: 0x10
