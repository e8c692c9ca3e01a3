# a texture needs an image or a pattern
ground:
  texture: {cell_m: 1}
