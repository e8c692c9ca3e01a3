# NaN inside the pose
robot:
  initial_pose: [.NaN, -8, 0]
