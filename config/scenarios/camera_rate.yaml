# The whole pipeline with an image at every camera frame (30 Hz): the default scenario
# (config/scenarios/default.yaml: the room, sigma = 0.5 px, estimated epipoles, the FOV-aware servo,
# depth correction) writing images/, a 30 fps video that plays in real time, the figures and the run
# page. Heavy: 4201 frames, about 540 MB of JPEG in images/ and 3 min of CPU (README, "Images and
# video"); the default writes one frame in six (5 per simulated second).
name: camera_rate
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
  # leaves: 1.9 cm at seed 4), and passing the target by up to 3 cm (step 2 measures z to about 1 cm).
  converged_x_m: 0.03
  passed_target_m: 0.03
output:
  images: camera_rate    # frame j at j / camera.rate_hz
  image_format: jpg
  plots: true
