# a negative colour component
background: [0.8, -0.1, 0.9]
