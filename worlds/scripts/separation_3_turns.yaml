# The wheel-separation protocol of the 2024 starter code (l3_estimate_wheel_baseline.py,
# NUM_ROTATIONS = 3): at rest, turn 3 times on the spot, stopped by the laser pointer (the true
# heading), and stop; b = r (dphi_r - dphi_l) / (3 * 2 pi). Run it in calibration_hall.
steps:
  - {wait_s: 1.0}
  - {rotate_turns: 3, yaw_rate_rps: 0.5, stop_by: truth}
  - {wait_s: 1.0}
