# a camera that never takes a frame
camera:
  rate_hz: 0
