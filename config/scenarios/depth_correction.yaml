# Issue 8: the second step, depth correction from the third view (the initial image). Start
# (-2, -25, -5 deg), close to the target's axis: step 1 (the paper's law) corrects x and phi but
# leaves 2.8 m of depth (zero dynamics (19)); step 2 drives along the axis until the epipole of the
# pair (initial, current) equals e_cx(0). Run it with `--set controller.depth_correction=false` to
# see step 1 alone.
name: depth_correction
robot:
  initial_pose: [-2, -25, -5]   # [x_m, z_m, phi_deg]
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
  depth_correction: true
  depth_M_mps: 0.5              # step-2 gain M_z
  depth_boundary_layer_m: 0.2   # boundary layer delta_z (as a depth at the believed d)
  depth_min_bearing_rad: 0.05   # |atan(e_tx(0)/alpha)| below this: depth unobservable
sim:
  dt_s: 0.01
  duration_s: 120.0
