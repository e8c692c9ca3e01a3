# a quad needs its v edge
quads:
  - {corner_m: [0, 0, 10], u_edge_m: [1, 0, 0]}
