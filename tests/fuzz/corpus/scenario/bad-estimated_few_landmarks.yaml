# estimated epipoles with a one-landmark scene (at least 8 are needed)
scene: scene.yaml
epipoles:
  source: estimated
