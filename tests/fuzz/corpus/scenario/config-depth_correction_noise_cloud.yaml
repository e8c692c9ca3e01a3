# Issue 8: depth correction on estimated epipoles. Fig. 6's start (-7, -20, -12 deg) and noise
# (sigma = 1 px, scenes/cloud.yaml); the pair (initial, current) is estimated like (current, target).
# T = 60 s (shorter than Fig. 6's 120 s, to keep the 10-seed test short); step 2 follows.
name: depth_correction_noise_cloud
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
  focal_mm: 6.0
  d_m: 12.0
  T_s: 60.0
  depth_correction: true
sim:
  dt_s: 0.01
  duration_s: 75.0
  seed: 1
  # The issue's bounds for noisy images: |x| <= 5 cm, |phi| <= 1 deg, |z| <= 20 cm. Step 2 ends within
  # the estimation error of e_i against e_cx(0) on either side of the target (seed 1: z = +11 cm), so
  # "passed the target" here means beyond that bound.
  converged_x_m: 0.05
  converged_phi_deg: 1.0
  passed_target_m: 0.2
