# the controller believes a zero focal length
controller:
  focal_mm: 0
