# Pixels in the loop (README, "Pixels in the loop"): the Fig. 2 a start on the textured room, the epipoles from
# ORB features detected in the rendered images and matched to the target image's (epipoles.source: images),
# planar_ransac, the near-goal hand-over to the resected camera (its 3-D points triangulated from the matches
# of the pair (initial, target)), depth correction, the drive limits of the default scenario, 30 Hz camera.
# The bounds of issue 20: |x| <= 5 cm, |phi| <= 1 deg, |z| <= 20 cm (sim.converged_*).
# Other Fig. 2 starts: --set robot.initial_pose=[-4,-14,0] (b), [7,-18,9], [-7,-20,-12].
# Heavy (about 4200 rendered frames): not a ctest; the 50-start sweep is config/sweeps/room_images.yaml.
name: fig2_a_images
scene: ../../scenes/room_textured.yaml
robot:
  initial_pose: [-3, -8, -30]   # [x_m, z_m, phi_deg]
  max_v_mps: 1.2
  max_w_radps: 2.0
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
  rate_hz: 30
epipoles:
  source: images
  estimator: planar_ransac
  handover: resection
features:
  detector: orb
  max_features: 1000
  ratio: 0.8
controller:
  focal_mm: 6.0
  d_m: 12.0
  T_s: 100.0
  Th_rad: 0.03
  kc: 0.4
  kt: 0.6
  kc_sm: 10.0
  kt_sm: 2.0
  M: 0.5
  N: 0.4
  depth_correction: true
  # The target's view must stay inside the current image, not only its axis point (README, Pixels in the loop):
  # seen from 30-40 m the room the target saw spans about +-13 deg, so the axis point is kept within
  # 28 - 13 = 15 deg of the optical axis, alpha tan(15 deg) = 160 px: a margin of 320 - 160 px.
  fov_axis_margin_px: 160
sim:
  dt_s: 0.01
  duration_s: 140.0            # step 2 runs after T = 100 s
  converged_x_m: 0.05
  converged_phi_deg: 1.0
  converged_z_m: 0.2
