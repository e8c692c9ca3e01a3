# a scenario whose scene names a missing texture
scene: scene_missing_texture.yaml
