# focal length must be positive
camera:
  focal_mm: -6
