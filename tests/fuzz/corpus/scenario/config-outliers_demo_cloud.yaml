# Outliers: 20 % of the correspondences replaced by random image points every frame,
# sigma = 0.5 px, a robust estimator (MAGSAC++), start (7, -18, 9 deg) of Fig. 2, a cloud of 160 points.
name: outliers_demo_cloud
scene: scene.yaml
robot:
  initial_pose: [7, -18, 9]   # [x_m, z_m, phi_deg]
camera:
  noise_px: 0.5
  outlier_ratio: 0.2
  rate_hz: 30
epipoles:
  source: estimated
  estimator: usac_magsac
  ransac_threshold_px: 1.5
sim:
  dt_s: 0.01
  duration_s: 120.0
  seed: 7
  # The Vision issue's bounds for noisy images: |x| <= 3 cm, |phi| <= 1 deg (depth is not controlled).
  converged_x_m: 0.03
  converged_phi_deg: 1.0
