world: turtlebot3_world
path: [[0.5, 0.5]]
mapper:
  pose_source: ekf
  ekf: {wheel_noise: -0.1}
