world: turtlebot3_world
robot: waffle_pi
path: [[0.5, 0.0], [0.5]]
