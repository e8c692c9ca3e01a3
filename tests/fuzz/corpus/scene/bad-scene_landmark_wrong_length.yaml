# a landmark has three coordinates
landmarks:
  - [1, 0]
