# an empty image path
quads:
  - {corner_m: [0, 0, 10], u_edge_m: [1, 0, 0], v_edge_m: [0, 1, 0], texture: {image: ""}}
