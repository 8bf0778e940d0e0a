wheel_radius: 0.033
