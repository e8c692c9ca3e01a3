# Issue 16's throughput target: 1000 random starts of the estimated room case at sigma = 1 px, on 2
# cores in at most 2 minutes. The case is the lead's baseline sweep (README, "Noise on the room"): the
# analytic scenario (the default before issue 19) with epipoles estimated from the room's landmarks (scenes/default.yaml), 30 Hz
# camera, fm_8point, 120 s; the same box and seed as config/sweeps/room_handover_s1.yaml, 1000 trials.
#   episervo sweep config/sweeps/room_s1_1000.yaml -j 2      # -> out/room_s1_1000/
# The sweep prints its throughput (trials per second). Results: README, "Performance".
name: room_s1_1000
base: ../scenarios/analytic.yaml
trials: 1000
seed: 7
vary:
  robot.initial_pose: {uniform: [[-8, -25, -30], [8, -6, 30]]}
set:
  scene: ../../scenes/default.yaml     # relative to this file
  epipoles.source: estimated
  camera.noise_px: 1
success:
  max_abs_x_m: 0.03
  max_abs_phi_deg: 0.5
