# A tour of turtlebot3_house's living room (around the table) from ROBOTIS's spawn (-3, 1), by odometry.
world: turtlebot3_house
robot: waffle_pi
seed: 1
path: [[-1.2, 1.0], [-1.2, 4.0], [-4.2, 4.0], [-4.2, 1.2], [-3.0, 0.5], [-0.8, 0.5]]
controller: {speed_mps: 0.2, steer_by: odometry}
mapper: {preset: default, pose_source: odometry}
