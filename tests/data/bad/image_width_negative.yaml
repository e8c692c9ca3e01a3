# a negative width
camera:
  image_size_px: [-640, 480]
