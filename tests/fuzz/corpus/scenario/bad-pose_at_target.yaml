# starting at the target
robot:
  max_v_mps: 1
  initial_pose: [0, 0, 0]
