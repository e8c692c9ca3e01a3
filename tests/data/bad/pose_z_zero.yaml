# in the target plane (z = 0): not behind the target
robot:
  initial_pose: [2, 0, 0]
