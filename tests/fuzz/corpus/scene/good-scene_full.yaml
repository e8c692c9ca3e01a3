# Every scene key.
name: full scene
background: [0.8, 0.85, 0.9]
ground: {enabled: true, height_m: 0.5, half_extent_m: 40, texture: {pattern: checker, color_a: [0.55, 0.55, 0.55], color_b: [0.35, 0.35, 0.35], cell_m: 1.0}}
landmark_color: [1, 0.1, 0.1]
landmarks:
  - [1.0, -0.5, 6.0]
  - {position_m: [2.0, 0.0, 8.0], color: [0, 1, 0]}
  - [-1.5, 0.3, 7.0]
  - [0.5, -1.0, 9.0]
  - [-2.0, -0.2, 5.0]
  - [2.5, 0.4, 10.0]
  - [-0.7, 0.9, 6.5]
  - [1.2, -1.3, 11.0]
quads:
  - {corner_m: [-4, -2, 12], u_edge_m: [8, 0, 0], v_edge_m: [0, 2.5, 0], texture: {image: textures/poster.png}}
boxes:
  - {center_m: [2, 0, 6], size_m: [1, 1, 1], yaw_deg: 20, texture: {pattern: stripes, color_a: [1, 1, 1], color_b: [0, 0, 0], cell_m: 0.25}}
  - center_m: [-2, 0, 7]
    size_m: [0.5, 1, 0.5]
