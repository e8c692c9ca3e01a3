# minus infinity
controller: {kc: -.Inf}
