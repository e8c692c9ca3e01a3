# infinity is refused
robot:
  max_v_mps: .inf
