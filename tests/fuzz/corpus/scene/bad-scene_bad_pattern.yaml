# checkers is not a pattern
ground:
  texture: {pattern: checkers}
