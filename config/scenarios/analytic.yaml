# The analytic fast path: the default start, the first case of the paper's Fig. 2, (-3, -8, -30 deg),
# with analytic epipoles (exact, from the true poses: no scene, no camera noise, no estimation) and no
# images: about 0.1 s of simulation. The FOV-aware servo (the default), the default switching.
# The same on the default scenario: --set epipoles.source=analytic (README, "The two commands").
name: analytic
robot:
  initial_pose: [-3, -8, -30]   # [x_m, z_m, phi_deg]
  max_v_mps: 1.2
  max_w_radps: 2.0
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
epipoles:
  source: analytic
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
sim:
  dt_s: 0.01
  duration_s: 120.0
