# Table I / Fig. 5: d = 14.56 m, controller believes 12 m.
name: table1_f6_d15
robot:
  initial_pose: [-4, -14, -25]   # [x_m, z_m, phi_deg]
  max_v_mps: 1.2
  max_w_radps: 2.0
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
epipoles:
  source: analytic
controller:
  switching: sign   # the paper's law (12), (15): reproduction; the default is `saturation` (README, The method)
  fov_aware: false   # the paper's references (18), no field-of-view constraint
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
