# confidence in (0, 1)
epipoles:
  confidence: 1
