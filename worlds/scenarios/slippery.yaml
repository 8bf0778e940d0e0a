# The lab tour on the Lab III Gazebo model's effective friction (mu 0.1 on the wheels and on its
# sliding caster blocks): the odometry drifts and the map shows it.
world: turtlebot3_world
robot: waffle_pi
seed: 1
script: ../scripts/lab_loop.yaml
mapper:
  preset: default
  pose_source: odometry
  # What the robot software believes of its wheels, gyro and beacons (the EKF pose sources):
  # the wheels slip a lot on this floor (and spin while the robot is pinned against a pillar),
  # the heading comes from the IMU's gyro (as the TurtleBot3 firmware's odometry takes it), and
  # non-line-of-sight ranges read long, so a range is read as an upper bound on the distance.
  ekf:
    wheel_noise: 0.6
    slip_fraction: 0.05
    range_stddev: 0.1
    ranges: upper_bound
    heading: gyro
    gyro_noise: 0.002
set: {floor.mu: 0.1, robot.caster_type: sliding}
