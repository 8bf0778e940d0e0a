# turtlebot3_world: ROBOTIS's Gazebo world (turtlebot3_simulations @ e9d809c,
# models/turtlebot3_world/model.sdf) in 2D at LiDAR height. Geometry from the SDF poses and the
# inch-unit Collada meshes (../shared/reference/worlds.md section 1), checked there against
# ROBOTIS's published map.pgm (all 870 occupied cells within 0.11 m).
name: turtlebot3_world
floor: {mu: 0.8}
spawn: [0.5, 0.0, 0.0]        # the ROB521 Lab III launch (ROBOTIS's default is -2.0, -0.5)
bounds: [-3.5, -3.5, 5.0, 3.5]  # covers the outer wall and the head hexagon
obstacles:
  # The outer wall: a hexagonal ring 0.3175 m thick, as six trapezoids (inner and outer vertices).
  - {type: polygon, label: wall_0, points: [[2.9329, 0], [3.2996, 0], [1.6498, 2.8575], [1.4665, 2.54]]}
  - {type: polygon, label: wall_1, points: [[1.4665, 2.54], [1.6498, 2.8575], [-1.6498, 2.8575], [-1.4665, 2.54]]}
  - {type: polygon, label: wall_2, points: [[-1.4665, 2.54], [-1.6498, 2.8575], [-3.2996, 0], [-2.9329, 0]]}
  - {type: polygon, label: wall_3, points: [[-2.9329, 0], [-3.2996, 0], [-1.6498, -2.8575], [-1.4665, -2.54]]}
  - {type: polygon, label: wall_4, points: [[-1.4665, -2.54], [-1.6498, -2.8575], [1.6498, -2.8575], [1.4665, -2.54]]}
  - {type: polygon, label: wall_5, points: [[1.4665, -2.54], [1.6498, -2.8575], [3.2996, 0], [2.9329, 0]]}
  # Nine pillars: cylinders r 0.15 on a 1.1 m grid.
  - {type: circle, center: [-1.1, -1.1], radius: 0.15}
  - {type: circle, center: [-1.1, 0], radius: 0.15}
  - {type: circle, center: [-1.1, 1.1], radius: 0.15}
  - {type: circle, center: [0, -1.1], radius: 0.15}
  - {type: circle, center: [0, 0], radius: 0.15}
  - {type: circle, center: [0, 1.1], radius: 0.15}
  - {type: circle, center: [1.1, -1.1], radius: 0.15}
  - {type: circle, center: [1.1, 0], radius: 0.15}
  - {type: circle, center: [1.1, 1.1], radius: 0.15}
  # head: hexagon R 1.1732 at (3.5, 0); only its -x part reaches into the arena.
  - {type: polygon, label: head, points: [[4.6732, 0], [4.0866, 1.016], [2.9134, 1.016], [2.3268, 0], [2.9134, -1.016], [4.0866, -1.016]]}
  # hands and feet: hexagons R 0.8066 straddling the flat walls at y = +-2.54.
  - {type: polygon, label: left_hand, points: [[2.6066, 2.7], [2.2033, 3.3985], [1.3967, 3.3985], [0.9934, 2.7], [1.3967, 2.0015], [2.2033, 2.0015]]}
  - {type: polygon, label: right_hand, points: [[2.6066, -2.7], [2.2033, -2.0015], [1.3967, -2.0015], [0.9934, -2.7], [1.3967, -3.3985], [2.2033, -3.3985]]}
  - {type: polygon, label: left_foot, points: [[-0.9934, 2.7], [-1.3967, 3.3985], [-2.2033, 3.3985], [-2.6066, 2.7], [-2.2033, 2.0015], [-1.3967, 2.0015]]}
  - {type: polygon, label: right_foot, points: [[-0.9934, -2.7], [-1.3967, -2.0015], [-2.2033, -2.0015], [-2.6066, -2.7], [-2.2033, -3.3985], [-1.3967, -3.3985]]}
# Range beacons (UWB indoor positioning) at four corners of the arena, 0.1-0.2 m inside its wall:
# the pillars, the head and the hands and feet block some lines of sight (non-line-of-sight
# ranges read long). The model: DW1000-class two-way ranging (README "World files").
beacons:
  rate: 10            # Hz, every anchor ranged at each sample
  noise_stddev: 0.05  # m
  dropout: 0.01       # per reading, line of sight
  nlos_dropout: 0.1   # per reading, through a solid
  nlos_bias: 0.3      # m, the mean of the exponential excess through a solid
  max_range: 30       # m
  anchors:
    - {id: A0, position: [-2.3, 0.9]}
    - {id: A1, position: [-2.3, -0.9]}
    - {id: A2, position: [1.9, -1.5]}
    - {id: A3, position: [1.9, 1.5]}
