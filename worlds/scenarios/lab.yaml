# ROB521 Lab III, Task 2: turtlebot3_world from the lab's spawn (0.5, 0, 0), a loop of the lanes
# around the pillars steering by odometry, mapped with the lab's mapper (ALPHA = BETA = 1, three
# obstacle cells, Bresenham, 1 cm cells) at the wheel-odometry poses.
world: turtlebot3_world
robot: waffle_pi
seed: 1
script: ../scripts/lab_loop.yaml
mapper: {preset: lab, pose_source: odometry}
