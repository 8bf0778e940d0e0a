# The wheel-radius protocol as the 2024 starter code teaches it (l3_estimate_wheel_radius.py,
# DRIVEN_DISTANCE = 0.75): at rest, drive 0.75 m straight, measured by the tape (the truth), and
# stop; the lab's node integrates the ticks while cmd_vel is non-zero and computes
# r = 2 x / (dphi_r + dphi_l) when it returns to exactly zero. Run it in calibration_hall.
steps:
  - {wait_s: 1.0}
  - {straight_m: 0.75, speed_mps: 0.1, stop_by: truth}
  - {wait_s: 1.0}
