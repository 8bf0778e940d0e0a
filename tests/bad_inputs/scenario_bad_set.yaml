world: turtlebot3_world
path: [[0, 0]]
set: {floor.muu: 0.1}
