# the step-2 gain M_z is positive
controller: {depth_M_mps: 0}
