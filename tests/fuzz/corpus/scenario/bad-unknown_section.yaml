# a misspelled section
controler:
  kc: 0.4
