# a scenario whose scene is not valid YAML
scene: scene.yaml
