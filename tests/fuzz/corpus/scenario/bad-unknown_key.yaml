# robot.max_v is not a key (robot.max_v_mps is)
robot:
  initial_pose: [-3, -8, -30]
  max_v: 1.0
