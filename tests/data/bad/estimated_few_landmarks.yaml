# estimated epipoles with a one-landmark scene (at least 8 are needed)
scene: ../good/scene_minimal.yaml
epipoles:
  source: estimated
