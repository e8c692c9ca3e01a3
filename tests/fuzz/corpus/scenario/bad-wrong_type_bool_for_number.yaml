# a boolean where a number is expected
camera:
  noise_px: true
