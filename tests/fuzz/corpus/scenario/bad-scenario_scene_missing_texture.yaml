# a scenario whose scene names a missing texture
scene: scene.yaml
