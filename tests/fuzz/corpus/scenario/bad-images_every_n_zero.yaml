# one frame every 0 periods
output:
  images: every_n
  images_every_n: 0
