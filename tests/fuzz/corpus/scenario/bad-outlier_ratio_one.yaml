# all points outliers
camera:
  outlier_ratio: 1
