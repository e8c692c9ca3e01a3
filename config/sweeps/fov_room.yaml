# Keeping the scene in view (issue 14; README, "Keeping the scene in view"): 200 random starts
# x in [-8, 8] m, z in [-25, -6] m, phi in [-30, 30] deg on the room scene, noise-free estimated
# epipoles (fm_8point, 30 Hz camera), the FOV-aware servo (the default), dt = 10 ms, 120 s.
# Success: |x| <= 2 cm and |phi| <= 0.5 deg at the end. The issue's bound counts the starts that see
# at least 20 landmarks at t = 0 (log.csv's `visible` on its first row: run with --keep-runs):
#   episervo sweep config/sweeps/fov_room.yaml --keep-runs -j 2      # -> out/fov_room/
#   python3 src/scripts/fov-sweep-report.py out/fov_room
name: fov_room
base: ../scenarios/analytic.yaml
trials: 200
seed: 14
vary:
  robot.initial_pose: {uniform: [[-8, -25, -30], [8, -6, 30]]}
set:
  scene: ../../scenes/default.yaml
  epipoles.source: estimated
  camera.noise_px: 0
  sim.dt_s: 0.01
  sim.duration_s: 120
success:
  max_abs_x_m: 0.02
  max_abs_phi_deg: 0.5
