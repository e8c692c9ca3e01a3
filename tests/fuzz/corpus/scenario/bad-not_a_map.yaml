# the document must be a map
- robot
- camera
