# a TAB in the indentation
controller:
	kc: 0.4
