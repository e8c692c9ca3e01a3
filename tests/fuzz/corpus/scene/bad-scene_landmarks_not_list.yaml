# landmarks is a list
landmarks: 3
