# The whole pipeline (README, "The two commands"): the room scene (scenes/default.yaml) seen by a
# 30 Hz camera with sigma = 0.5 px of pixel noise, epipoles estimated from the projected
# correspondences (planar_ransac, the near-goal hand-over to the resected camera), the FOV-aware servo,
# depth correction (step 2) after T = 100 s, rendered camera images, the composite video, the figures
# and the run page (out/default/index.html). Start: the first case of the paper's Fig. 2, (-3, -8, -30 deg).
# Analytic path: --set epipoles.source=analytic (the noise below is then not applied, with a warning);
# fast path, analytic epipoles and no images: config/scenarios/analytic.yaml.
name: default
scene: ../../scenes/default.yaml
robot:
  initial_pose: [-3, -8, -30]   # [x_m, z_m, phi_deg]
  max_v_mps: 1.2
  max_w_radps: 2.0
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
  rate_hz: 30
  noise_px: 0.5
epipoles:
  source: estimated
  estimator: planar_ransac
  handover: resection
  filter_tau_s: 0.3    # low-pass of the epipoles' bearings: v's total variation 5x lower (README, Filtering the epipoles)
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
sim:
  dt_s: 0.01
  duration_s: 140.0
  seed: 1
  # Issue 15's bounds for noisy images: |x| <= 3 cm (the analytic 1 cm is below what sigma = 0.5 px
  # leaves: 1.28 cm at seed 4), and passing the target by up to 3 cm (step 2 measures z to about 1 cm).
  converged_x_m: 0.03
  passed_target_m: 0.03
output:
  images: every_n
  images_every_n: 20     # 5 frames per simulated second: the run within 60 s on 2 cores (README)
  image_format: jpg
  plots: true
