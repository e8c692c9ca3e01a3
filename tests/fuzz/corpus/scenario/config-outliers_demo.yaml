# Outliers on the room (scenes/default.yaml): 20 % of the correspondences replaced by random image
# points every frame, sigma = 1 px, the robust planar-motion estimator (planar_ransac, 3 px = 3 sigma),
# the near-goal hand-over to the resected camera, depth correction after T = 100 s, start (7, -18, 9 deg)
# of Fig. 2. The cloud scene version (MAGSAC++, sigma = 0.5 px): outliers_demo_cloud.yaml.
name: outliers_demo
scene: scene.yaml
robot:
  initial_pose: [7, -18, 9]   # [x_m, z_m, phi_deg]
camera:
  noise_px: 1.0
  outlier_ratio: 0.2
  rate_hz: 30
epipoles:
  source: estimated
  estimator: planar_ransac
  ransac_threshold_px: 3.0
  handover: resection
controller:
  depth_correction: true
sim:
  dt_s: 0.01
  duration_s: 140.0
  seed: 7
  converged_x_m: 0.03
  converged_z_m: 0.15
  passed_target_m: 0.03
