# a section must be a map
robot: 3
