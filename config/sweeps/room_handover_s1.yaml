# Issue 15's bound on the room: 100 random starts, epipoles estimated from the room's landmarks
# (scenes/default.yaml) with sigma = 1 px at 30 Hz, the planar-motion estimator, the near-goal
# hand-over to the resected camera, and depth correction; success = the depth-corrected bounds.
# The starts are those of the lead's baseline sweep (same box, seed 7): on main (fm_8point, no
# hand-over, no depth correction) 2/100 reached |x| <= 3 cm, |phi| <= 0.5 deg (71/100 noise-free).
#   episervo sweep config/sweeps/room_handover_s1.yaml -j 2      # -> out/room_handover_s1/
# Step 2 runs on the resected pose (depth and lateral aim, controller.depth_lateral_distance_m); the
# hand-over's scene grows on the way in (epipoles.resection_growth_views, 8 by default) and is
# bundle-adjusted over keyframes of the path (epipoles.resection_refine_keyframes, 16 by default).
# Measured 2026-12-24: 93/100 within the bounds, all 89 starts that see >= 20 landmarks at t = 0, worst
# |x| 2.25 cm (without the bundle adjustment: 92/100, 89/89, 2.93 cm; with
# epipoles.resection_growth_views = 0 as well: 82/100, 81/89; main a5f1f06 before step 2 on the resected
# pose: 68/100, 67/89). Results and the misses' causes: README, "Noise on the room".
name: room_handover_s1
base: ../scenarios/analytic.yaml
trials: 100
seed: 7
vary:
  robot.initial_pose: {uniform: [[-8, -25, -30], [8, -6, 30]]}
set:
  scene: ../../scenes/default.yaml     # relative to this file
  epipoles.source: estimated
  epipoles.estimator: planar
  epipoles.handover: resection
  camera.noise_px: 1
  controller.depth_correction: true
  sim.duration_s: 140                  # step 2 runs after T = 100 s (the Fig. 2 scenarios' 140 s)
success:
  max_abs_x_m: 0.03
  max_abs_phi_deg: 0.5
  max_abs_z_m: 0.15
