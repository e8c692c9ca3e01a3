# a negative residual gate
epipoles:
  max_sampson_rms_px: -1
