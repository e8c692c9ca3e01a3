# more keyframes than the bundle adjustment's fixed slots hold
epipoles:
  resection_refine_keyframes: 17
