# u and v edges are parallel
quads:
  - {corner_m: [0, 0, 10], u_edge_m: [1, 0, 0], v_edge_m: [2, 0, 0]}
