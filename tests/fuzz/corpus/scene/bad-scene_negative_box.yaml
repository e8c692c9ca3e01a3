# a box with a negative size
boxes:
  - center_m: [2, 0, 6]
    size_m: [1, -1, 1]
