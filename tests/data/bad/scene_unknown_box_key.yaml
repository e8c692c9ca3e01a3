# yaw_rad is not a box key (yaw_deg is)
boxes:
  - {center_m: [0, 0, 6], size_m: [1, 1, 1], yaw_rad: 0.3}
