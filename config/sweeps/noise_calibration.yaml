# Robustness to image noise and calibration error: epipoles estimated from the cloud scene's
# landmarks with Gaussian pixel noise sigma = 1 px, a true focal length drawn in [5, 7] mm while
# the controller believes 6 mm, and random initial poses. Each trial's noise comes from its own
# sim.seed, derived from (seed, trial id).
#   episervo sweep config/sweeps/noise_calibration.yaml         # -> out/noise_calibration/
name: noise_calibration
base: ../scenarios/analytic.yaml
trials: 20
seed: 2
vary:
  camera.focal_mm: {uniform: [5, 7]}
  robot.initial_pose: {uniform: [[-6, -20, -20], [6, -8, 20]]}
set:
  scene: ../../scenes/cloud.yaml       # relative to this file (160 points at all depths)
  epipoles.source: estimated
  epipoles.estimator: fm_8point
  camera.noise_px: 1
  controller.focal_mm: 6
success:                             # the depth is not controlled by the law (zero dynamics): no max_abs_z_m
  max_abs_x_m: 0.1
  max_abs_phi_deg: 2
