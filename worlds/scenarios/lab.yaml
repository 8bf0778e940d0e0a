# ROB521 Lab III, Task 2: turtlebot3_world from the lab's spawn (0.5, 0, 0), a loop of the lanes
# around the pillars steering by odometry, mapped with the lab's mapper (ALPHA = BETA = 1, three
# obstacle cells, Bresenham, 1 cm cells) at the wheel-odometry poses. The three obstacle cells
# are the end cell and the two behind it (past_hit, one of the two readings of the handout's
# "pixels at the end of a lidar beam"): with before_hit the wall is drawn 2 cm in front of itself.
world: turtlebot3_world
robot: waffle_pi
seed: 1
script: ../scripts/lab_loop.yaml
mapper: {preset: lab, pose_source: odometry, obstacle_side: past_hit}
