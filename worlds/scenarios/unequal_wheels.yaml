# The lab tour with wheels of unequal radius (32.5 / 33.5 mm) that the software believes are
# both 33 mm: the odometry turns where the robot does not.
world: turtlebot3_world
robot: waffle_pi
seed: 1
script: ../scripts/lab_loop.yaml
mapper: {preset: default, pose_source: odometry}
set: {robot.wheel_radius_left: 0.0325, robot.wheel_radius_right: 0.0335}
