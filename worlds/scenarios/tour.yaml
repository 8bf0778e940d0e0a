# A default-preset (OctoMap semantics, 5 cm) tour of turtlebot3_world's lanes, by odometry.
world: turtlebot3_world
robot: waffle_pi
seed: 1
path: [[0.55, 0.0], [0.55, 0.55], [-0.55, 0.55], [-0.55, -0.55], [0.55, -0.55], [0.55, 0.55], [1.65, 0.55], [1.65, -0.55], [0.55, -0.55]]
controller: {speed_mps: 0.2, steer_by: odometry}
mapper: {preset: default, pose_source: odometry}
