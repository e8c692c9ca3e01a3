# the step-2 boundary layer is positive
controller:
  depth_boundary_layer_m: -0.2
