# The wheel-radius protocol of the 2022 report: 10 m straight, measured by the tape, then stop.
# Run it in calibration_hall (odolab calibrate radius runs the same, with statistics).
steps:
  - {wait_s: 1.0}
  - {straight_m: 10.0, speed_mps: 0.2, stop_by: truth}
  - {wait_s: 1.0}
