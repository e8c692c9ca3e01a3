# YAML merge keys are not supported: `<<` is an unknown key
controller:
  <<: {kc: 0.4}
