# pixel counts are integers
camera:
  image_size_px: [640, 480.5]
