# Dotted keys may be written flat, as with --set.
controller.kc: 0.45
camera.noise_px: 0.5
robot: {max_v_mps: 1.0}
