# A few keys; everything else keeps its default.
robot:
  initial_pose: [-3, -8, -30]
sim: {duration_s: 10}
