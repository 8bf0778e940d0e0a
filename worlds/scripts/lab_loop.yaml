# A loop of turtlebot3_world's lanes from the Lab III spawn (0.5, 0, 0), which sits between the
# pillars at (0, 0) and (1.1, 0): turn to face +y, drive the square of lanes between the pillar
# rows (x, y = +-0.55) steering by odometry, come back, and make one in-place turn stopped by the
# "laser pointer" (the true heading).
steps:
  - {wait_s: 0.5}
  - {rotate_turns: 0.25, yaw_rate_rps: 1.0}
  - {waypoints: [[0.55, 0.55], [-0.55, 0.55], [-0.55, -0.55], [0.55, -0.55], [0.55, 0.0]], speed_mps: 0.2, steer_by: odometry}
  - {rotate_turns: 1, yaw_rate_rps: 1.0, stop_by: truth}
  - {straight_m: 0.02, speed_mps: 0.05, stop_by: truth}
