# feature loss acts on image points: the analytic source has none
faults:
  feature_loss_start_s: 10
  feature_loss_duration_s: 2
