# a landmark map needs position_m
landmarks:
  - {color: [0, 1, 0]}
