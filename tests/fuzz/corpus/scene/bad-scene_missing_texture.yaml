# the texture file does not exist
quads:
  - {corner_m: [-4, -2, 12], u_edge_m: [8, 0, 0], v_edge_m: [0, 2.5, 0]}
  - corner_m: [-4, -2, 14]
    u_edge_m: [8, 0, 0]
    v_edge_m: [0, 2.5, 0]
    texture:
      image: textures/no_such_poster.png
