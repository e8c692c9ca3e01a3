landmarks:
  - [1, 0, 5]
