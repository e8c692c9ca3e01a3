# the same key nested and flat
controller:
  kc: 0.4
controller.kc: 0.5
