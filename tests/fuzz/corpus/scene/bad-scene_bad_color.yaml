# a colour component above 1
landmarks:
  - [1, 0, 5]
  - {position_m: [2, 0, 8], color: [1.5, 0, 0]}
