# the scene is a directory, not a file
scene: ../good
