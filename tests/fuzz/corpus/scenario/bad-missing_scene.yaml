# the scene file does not exist
scene: scene.yaml
