# An empty floor: nothing for the LiDAR to see, nothing to bump into.
name: empty
floor: {mu: 0.8}
spawn: [0.0, 0.0, 0.0]
bounds: [-10, -10, 10, 10]
