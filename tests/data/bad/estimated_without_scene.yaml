# estimated epipoles need image points, hence a scene
epipoles:
  source: estimated
