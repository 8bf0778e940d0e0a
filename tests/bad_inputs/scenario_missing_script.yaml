world: turtlebot3_world
script: no_such_script.yaml
