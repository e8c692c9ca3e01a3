# Eight landmarks on the plane z = 10: legal, but not for estimated epipoles.
landmarks:
  - [-2, -1, 10]
  - [-1, 1, 10]
  - [0, -1, 10]
  - [1, 1, 10]
  - [2, -1, 10]
  - [-2, 1, 10]
  - [0, 1, 10]
  - [2, 1, 10]
