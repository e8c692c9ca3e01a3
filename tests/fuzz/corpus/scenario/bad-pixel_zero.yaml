# pixel size zero: alpha_x would be infinite
camera:
  focal_mm: 6
  pixel_mm: 0
