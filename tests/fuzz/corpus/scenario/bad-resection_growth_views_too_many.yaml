# more views than the growth's fixed slots hold
epipoles:
  resection_growth_views: 17
