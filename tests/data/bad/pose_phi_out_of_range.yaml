# heading -120 deg: the target is behind the camera
robot:
  initial_pose: [-3, -8, -120]
