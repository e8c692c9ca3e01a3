# an explicitly tagged scalar is a string
controller: {kc: !!float 1}
