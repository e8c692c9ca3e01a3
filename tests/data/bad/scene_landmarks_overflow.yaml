# eight landmarks 1e308 m to the right: their centroid overflows
landmarks:
  - [1e+308, -1, 10]
  - [1e+308, 1, 11]
  - [1e+308, -1, 12]
  - [1e+308, 1, 9]
  - [1e+308, -1, 13]
  - [1e+308, 1, 8]
  - [1e+308, 1, 14]
  - [1e+308, 2, 10.5]
