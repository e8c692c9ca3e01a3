# Dotted keys may be written flat, as with --set.
controller.kc: 0.45
camera.noise_px: 0.5
epipoles.source: estimated
robot: {max_v_mps: 1.0}
