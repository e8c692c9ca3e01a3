# Fault injection (sim/faults.h): the start (7, -18, 9 deg) of Fig. 2 on estimated epipoles (the room
# scene, no pixel noise), with every fault at once: 10 % of the camera frames lost, jitter of +-10 ms on
# the frame times, the image frozen for 1 s at t = 20 s, 90 % of the features lost for 2 s at t = 30 s
# (the estimate is refused: hold), a burst of 20 % outliers for 2 s at t = 50 s (GC-RANSAC copes) and
# one NaN epipole at t = 60 s (hold until the next frame). See README "Limits and failure behaviour".
name: faults_demo
scene: ../../scenes/default.yaml
robot:
  initial_pose: [7, -18, 9]   # [x_m, z_m, phi_deg]
camera:
  rate_hz: 30
epipoles:
  source: estimated
  estimator: usac_accurate
sim:
  dt_s: 0.01
  duration_s: 120.0
  seed: 3
faults:
  drop_probability: 0.1
  period_jitter_s: 0.01
  freeze_start_s: 20
  freeze_duration_s: 1
  feature_loss_start_s: 30
  feature_loss_duration_s: 2
  feature_loss_fraction: 0.9
  outlier_burst_start_s: 50
  outlier_burst_duration_s: 2
  outlier_burst_ratio: 0.2
  nan_at_s: 60
