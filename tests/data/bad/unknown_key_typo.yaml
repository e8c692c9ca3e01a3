# kc_sm misspelled (one letter doubled)
controller:
  kc: 0.4
  kcc_sm: 10
