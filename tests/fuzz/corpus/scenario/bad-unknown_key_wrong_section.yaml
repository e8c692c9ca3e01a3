# a key in the wrong section
camera:
  focal_mm: 6
  max_w_radps: 1.0
