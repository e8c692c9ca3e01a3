# infinity in a colour
landmark_color: [1, .inf, 0]
