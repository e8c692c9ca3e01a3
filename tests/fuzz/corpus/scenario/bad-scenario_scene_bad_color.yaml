# a scenario whose scene has a colour out of range
scene: scene.yaml
