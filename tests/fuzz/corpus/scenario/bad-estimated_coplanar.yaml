# estimated epipoles with a scene whose landmarks all lie in one plane
scene: scene.yaml
epipoles:
  source: estimated
