# a floor of no size
ground: {enabled: true, half_extent_m: 0}
