# M is positive
controller: {M: -0.5}
