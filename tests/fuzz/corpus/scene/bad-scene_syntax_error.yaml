# a bad indentation
landmarks:
  - [1, 0, 5]
 quads: []
