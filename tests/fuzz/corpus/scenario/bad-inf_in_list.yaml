# infinity inside a list
robot:
  initial_pose:
    - 1
    - -.inf
    - 0
