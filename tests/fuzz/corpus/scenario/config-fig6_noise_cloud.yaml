# Fig. 6: image noise. Epipoles estimated from a cloud of 160 landmarks (scenes/cloud.yaml) with
# Gaussian pixel noise sigma = 1 px, T = 120 s, start (-7, -20, -12 deg).
name: fig6_noise_cloud
scene: scene.yaml
robot:
  initial_pose: [-7, -20, -12]   # [x_m, z_m, phi_deg]
  max_v_mps: 1.2
  max_w_radps: 2.0
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
  noise_px: 1.0
  rate_hz: 30
epipoles:
  source: estimated
  estimator: fm_8point
controller:
  switching: sign   # the paper's law (12), (15): reproduction; the default is `saturation` (README, The method)
  fov_aware: false   # the paper's references (18), no field-of-view constraint
  focal_mm: 6.0
  d_m: 12.0
  T_s: 120.0
sim:
  dt_s: 0.01
  duration_s: 140.0
  seed: 1
  # The Vision issue's bounds for noisy images: |x| <= 3 cm, |phi| <= 1 deg (depth is not controlled).
  converged_x_m: 0.03
  converged_phi_deg: 1.0
