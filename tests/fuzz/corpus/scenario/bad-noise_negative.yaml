# noise is a standard deviation
camera:
  noise_px: -1
