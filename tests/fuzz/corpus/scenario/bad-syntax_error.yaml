# an unclosed flow sequence
robot:
  initial_pose: [1, -8, 0
  max_v_mps: 1
