# a scalar where a list is expected
camera:
  image_size_px: 640
