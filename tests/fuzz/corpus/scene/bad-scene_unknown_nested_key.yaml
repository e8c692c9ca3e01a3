# texture.imag misspells texture.image
quads:
  - corner_m: [-4, -2, 12]
    u_edge_m: [8, 0, 0]
    v_edge_m: [0, 2.5, 0]
    texture: {imag: poster.png}
