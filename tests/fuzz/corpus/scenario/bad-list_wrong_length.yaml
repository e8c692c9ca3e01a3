# the pose has three components
robot:
  initial_pose: [1, -8]
