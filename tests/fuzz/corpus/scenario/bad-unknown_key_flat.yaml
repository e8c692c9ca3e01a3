# a flat dotted key without its unit suffix
sim.dt: 0.01
