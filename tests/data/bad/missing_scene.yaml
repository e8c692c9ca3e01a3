# the scene file does not exist
scene: no_such_scene.yaml
