# jitter of half a period or more could reorder frames (camera.rate_hz defaults to 30 Hz)
faults:
  period_jitter_s: 0.02
