# a frame is lost with a probability: 1 would lose every frame
faults:
  drop_probability: 1
