# starting in front of the target (z > 0)
robot:
  initial_pose: [1, 5, 0]
