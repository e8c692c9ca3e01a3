# a truncated name
camera:
  focal: 6
