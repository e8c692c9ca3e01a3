# a quad is a map
quads:
  - 3
