# not an estimator
epipoles:
  estimator: ransac
