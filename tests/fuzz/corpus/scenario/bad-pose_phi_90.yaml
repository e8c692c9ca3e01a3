# heading 90 deg: the target is out of view
robot:
  initial_pose: [-1, -5, 90]
