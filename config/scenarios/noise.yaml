# Image noise on the room: the default pipeline at sigma = 1 px (twice the default's 0.5 px) from
# Fig. 2's third start (7, -18, 9 deg), which crosses the singularity: epipoles estimated from the
# projected correspondences of scenes/default.yaml (planar_ransac, the near-goal hand-over to the
# resected camera), depth correction after T = 100 s, no images (add --set output.images=every_n).
# Bounds: issue 15's for noisy images, |x| <= 3 cm, |phi| <= 0.5 deg, |z| <= 15 cm (README, "Noise on
# the room", where the same settings are measured over 10 seeds and 100 starts).
name: noise
scene: ../../scenes/default.yaml
robot:
  initial_pose: [7, -18, 9]   # [x_m, z_m, phi_deg]
  max_v_mps: 1.2
  max_w_radps: 2.0
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
  rate_hz: 30
  noise_px: 1.0
epipoles:
  source: estimated
  estimator: planar_ransac
  handover: resection
controller:
  focal_mm: 6.0
  d_m: 12.0
  T_s: 100.0
  depth_correction: true
sim:
  dt_s: 0.01
  duration_s: 140.0
  seed: 1
  converged_x_m: 0.03
  converged_z_m: 0.15
  passed_target_m: 0.03
