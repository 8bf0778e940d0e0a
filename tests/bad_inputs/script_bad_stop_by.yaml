steps:
  - {straight_m: 1.0}
  - {rotate_turns: 1, stop_by: feel}
