# The wheel-separation protocol of the 2022 report: 10 in-place turns stopped by the laser
# pointer, then stop. Run it in calibration_hall (odolab calibrate separation runs the same).
steps:
  - {wait_s: 1.0}
  - {rotate_turns: 10, yaw_rate_rps: 0.5, stop_by: truth}
  - {wait_s: 1.0}
