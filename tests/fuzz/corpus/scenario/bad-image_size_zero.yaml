# a zero image height
camera:
  image_size_px: [640, 0]
