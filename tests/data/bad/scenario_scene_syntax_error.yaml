# a scenario whose scene is not valid YAML
scene: scene_syntax_error.yaml
