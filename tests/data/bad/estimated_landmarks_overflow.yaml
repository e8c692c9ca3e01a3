# estimated epipoles with landmarks so far away (1e308 m) that their spread overflows
scene: scene_landmarks_overflow.yaml
epipoles:
  source: estimated
