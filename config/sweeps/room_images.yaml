# Issue 20's sweep: 50 random starts on the textured room (scenes/room_textured.yaml), epipoles from ORB
# features detected in the rendered images and matched (epipoles.source: images), planar_ransac, hand-over,
# depth correction, 30 Hz camera, 140 s; success = the issue's bounds |x| <= 5 cm, |phi| <= 1 deg, |z| <= 20 cm.
# The box and seed of the room sweeps (room_handover_s1.yaml), 50 trials.
#   episervo sweep config/sweeps/room_images.yaml -j 2      # -> out/room_images/
# Results: README, "Pixels in the loop".
name: room_images
base: ../pixels/fig2_a_images.yaml
trials: 50
seed: 7
vary:
  robot.initial_pose: {uniform: [[-8, -25, -30], [8, -6, 30]]}
success:
  max_abs_x_m: 0.05
  max_abs_phi_deg: 1.0
  max_abs_z_m: 0.2
