# an interval cannot start before t = 0
faults:
  freeze_start_s: -1
  freeze_duration_s: 1
