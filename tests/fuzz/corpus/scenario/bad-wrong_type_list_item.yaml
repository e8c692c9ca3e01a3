# a string inside the pose
robot:
  initial_pose: [-3, minus eight, -30]
