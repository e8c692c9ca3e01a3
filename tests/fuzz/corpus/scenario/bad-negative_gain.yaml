# gains are positive
controller:
  kc: 0.4
  kc_sm: -10
