steps:
  - {straight_m: 1.0, speed_mps: 0}
