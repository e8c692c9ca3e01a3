# Every scenario key, each set to a value that differs from its default.
name: full fixture
scene: scene_full.yaml
robot:
  initial_pose: [7, -18, 9]
  max_v_mps: 0.9
  max_w_radps: 1.5
  max_a_mps2: 0.4
  max_alpha_radps2: 1.8
  actuator_tau_s: 0.04
camera:
  focal_mm: 5.5
  pixel_mm: 0.012
  image_size_px: [800, 600]
  noise_px: 1
  outlier_ratio: 0.1
  rate_hz: 25
epipoles:
  source: estimated
  estimator: usac_magsac
  ransac_threshold_px: 1.5
  confidence: 0.99
  min_points: 12
  degenerate_frames_to_stop: 5
  min_parallax_ratio: 3
  min_parallax_px: 0.25
  rotation_tolerance: 0.07
  refit_threshold_px: 2.5
  max_sampson_rms_px: 6
  handover: resection
  handover_distance: 0.3
  resection_threshold_px: 5
  resection_growth_views: 6
  resection_refine_keyframes: 12
  resection_max_rms_px: 3.5
  filter_tau_s: 0.25
controller:
  type: pbvs
  focal_mm: 6.3
  d_m: 10
  T_s: 80
  Th_rad: 0.05
  kc: 0.5
  kt: 0.7
  kc_sm: 12
  kt_sm: 3
  M: 0.6
  N: 0.3
  singular_ecx_px: 90
  boundary_layer_px: 1.5
  depth_correction: true
  depth_M_mps: 0.4
  depth_boundary_layer_m: 0.15
  depth_min_bearing_rad: 0.07
  switching: super_twisting
  layer_margin: 1.5
  sta_L_pxps2: 2
  arrival_distance_m: 0.02
  fov_aware: false
  fov_margin_px: 60
  fov_ratio: 0.8
  fov_reference_fraction: 0.85
  fov_axis_margin_px: 10
  fov_reverse_bearing_deg: 42
  fov_switch_bearing_deg: 35
  pbvs_k_rho: 0.25
  pbvs_k_alpha: 0.6
  pbvs_k_beta: -0.12
  ibvs_lambda_0: 0.6
  ibvs_lambda_inf: 0.15
  ibvs_lambda_slope: 3
  ibvs_min_points: 5
  two_step_v_mps: 0.25
  two_step_lambda_t: 2.5
  two_step_kc: 1.2
  two_step_tol_px: 1.5
  two_step_lambda_z: 0.4
  depth_lateral_distance_m: 1.5   # step 2 on the resected pose: aim L beyond the target
sim:
  dt_s: 0.02
  duration_s: 90
  seed: 18446744073709551615
  converged_x_m: 0.02
  converged_phi_deg: 0.75
  passed_target_m: 0.02
  converged_z_m: 0.2
  lost_after_s: 2
output:
  images: every_n
  images_every_n: 5
  image_format: jpg
  video: false
  plots: true
faults:
  drop_probability: 0.05
  freeze_start_s: 10
  freeze_duration_s: 0.5
  feature_loss_start_s: 20
  feature_loss_duration_s: 1
  feature_loss_fraction: 0.8
  outlier_burst_start_s: 30
  outlier_burst_duration_s: 2
  outlier_burst_ratio: 0.3
  nan_at_s: 40
  period_jitter_s: 0.005
features:
  detector: sift
  max_features: 500
  ratio: 0.7
