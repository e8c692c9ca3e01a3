# an image texture takes no pattern keys
boxes:
  - center_m: [0, 0, 5]
    size_m: [1, 1, 1]
    texture: {image: textures/poster.png, cell_m: 1}
