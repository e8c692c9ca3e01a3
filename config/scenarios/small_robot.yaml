# A small differential-drive robot driven at the camera rate: Fig. 2's third start (7, -18, 9 deg),
# which crosses the singularity, with the drive of a Kobuki base (TurtleBot 2) and the default
# switching (saturation; README, The method, "Smooth switching"). Analytic epipoles, dt = 1/30 s.
# Run it on images with --set epipoles.source=estimated --set scene=scenes/default.yaml.
# Drive (README, "Actuators"; order: law -> velocity saturation -> acceleration limit -> lag):
#   max_v_mps 0.7          Kobuki specification: maximum translational velocity 70 cm/s
#   max_w_radps 1.5        below the Kobuki's 110 deg/s (1.92 rad/s), above which its gyro degrades
#                          (its maximum rotational velocity is 180 deg/s)
#   max_a_mps2 0.3         the acceleration limit kobuki_velocity_smoother ships (accel_lim_v: 0.3)
#   max_alpha_radps2 2.0   below the smoother's accel_lim_w (3.5 rad/s^2): a camera on a mast
#   actuator_tau_s 0.05    an assumed 50 ms velocity-loop time constant (not a data-sheet value)
name: small_robot
robot:
  initial_pose: [7, -18, 9]   # [x_m, z_m, phi_deg]
  max_v_mps: 0.7
  max_w_radps: 1.5
  max_a_mps2: 0.3
  max_alpha_radps2: 2.0
  actuator_tau_s: 0.05
camera:
  focal_mm: 6.0
  pixel_mm: 0.01
  image_size_px: [640, 480]
  rate_hz: 30
epipoles:
  source: analytic
controller:
  switching: saturation
  focal_mm: 6.0
  d_m: 12.0
  T_s: 100.0
sim:
  dt_s: 0.0333333333333333
  duration_s: 120.0
