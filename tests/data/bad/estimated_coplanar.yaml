# estimated epipoles with a scene whose landmarks all lie in one plane
scene: ../good/scene_planar.yaml
epipoles:
  source: estimated
