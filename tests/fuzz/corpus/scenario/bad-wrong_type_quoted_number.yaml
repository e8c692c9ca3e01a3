# a quoted number is a string
camera:
  noise_px: "1"
