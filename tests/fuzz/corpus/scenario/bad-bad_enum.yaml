# `estimate` is not a source
epipoles:
  source: estimate
