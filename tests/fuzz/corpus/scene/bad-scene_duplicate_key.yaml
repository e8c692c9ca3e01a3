# background twice
background: [0.8, 0.85, 0.9]
name: duplicated
background: [0, 0, 0]
