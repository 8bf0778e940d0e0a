steps:
  - {straight_m: 1.0, speed_mps: 0.2, stop_by: odometry}
  - {rotate_turns: 2, yaw_rate_radps: 1.0, stop_by: truth}
  - {twist: [0.1, 0.2], duration_s: 3}
