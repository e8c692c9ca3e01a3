# larger than an int
camera:
  image_size_px: [640, 4294967296]
