# two camera sections
camera:
  focal_mm: 6
sim:
  dt_s: 0.01
camera:
  pixel_mm: 0.01
