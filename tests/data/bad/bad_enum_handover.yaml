# not a hand-over
epipoles:
  handover: resect
