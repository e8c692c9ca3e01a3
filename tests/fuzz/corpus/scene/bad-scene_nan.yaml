# a NaN coordinate
landmarks:
  - [1, 0, 5]
  - [.nan, 0, 5]
