world: turtlebot3_world
path: [[0, 0]]
mapper: {preset: octomap}
