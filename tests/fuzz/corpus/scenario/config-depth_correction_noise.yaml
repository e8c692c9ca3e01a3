# Depth correction (step 2) under image noise, on the room (scenes/default.yaml): Fig. 6's start
# (-7, -20, -12 deg), sigma = 1 px on both images, 30 Hz camera, the planar-motion estimator and the
# near-goal hand-over to the resected camera, step 2 on the resected pose after T = 60 s (shorter than
# Fig. 6's 120 s). The cloud scene version (fm_8point, step 2 on the third view): depth_correction_noise_cloud.yaml.
name: depth_correction_noise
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
  estimator: planar
  handover: resection
controller:
  focal_mm: 6.0
  d_m: 12.0
  T_s: 60.0
  depth_correction: true
sim:
  dt_s: 0.01
  duration_s: 90.0
  seed: 1
  converged_x_m: 0.03
  converged_z_m: 0.15
  passed_target_m: 0.03
