# a list as a map key
? [a, b]
: 1
