# an alias inside the node it names: an infinite value (was a stack overflow)
robot:
  initial_pose: &p [-3, -8, *p]
