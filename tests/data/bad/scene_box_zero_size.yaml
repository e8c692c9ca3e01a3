# a flat box
boxes:
  - {center_m: [0, 0, 6], size_m: [0, 1, 1]}
