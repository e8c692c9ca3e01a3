# the scene is a directory, not a file
scene: scene.yaml
