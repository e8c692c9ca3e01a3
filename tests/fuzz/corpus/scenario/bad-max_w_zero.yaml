# actuator limit zero
robot:
  max_w_radps: 0
