# Fig. 6: image noise, on the room (scenes/default.yaml: 66 landmarks seen from the target, mostly
# 10-20 m away), sigma = 1 px on both images, 30 Hz camera, T = 120 s, start (-7, -20, -12 deg), the
# paper's law (sign switching, references (18)), no depth correction (the depth is not controlled).
# Epipoles by the planar-motion estimator, the near-goal hand-over to the resected camera (README,
# "Noise on the room"). The cloud scene version (fm_8point, 160 points): fig6_noise_cloud.yaml.
name: fig6_noise
scene: ../../scenes/default.yaml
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
  switching: sign   # the paper's law (12), (15): reproduction; the default is `saturation` (README, The method)
  fov_aware: false   # the paper's references (18), no field-of-view constraint
  focal_mm: 6.0
  d_m: 12.0
  T_s: 120.0
sim:
  dt_s: 0.01
  duration_s: 140.0
  seed: 1
  # Issue 15's bounds at sigma = 1 px: |x| <= 3 cm, |phi| <= 0.5 deg (the depth is not controlled). The
  # paper's 1 cm does not hold at every seed: over seeds 1-10 the final |x| is up to 2.7 cm, the error of
  # the resected lateral position, which the target image's 1 px noise sets (README, Noise on the room).
  converged_x_m: 0.03
  converged_phi_deg: 0.5
