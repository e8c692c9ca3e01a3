# landmark (singular) is not a key
landmark:
  - [1, 0, 5]
