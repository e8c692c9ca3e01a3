# estimated epipoles with landmarks so far away (1e308 m) that their spread overflows
scene: scene.yaml
epipoles:
  source: estimated
