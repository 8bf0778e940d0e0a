# office_corridors: a 20 m x 12 m floor of offices off one corridor, for mapping runs that
# leave the LiDAR's 3.5 m range behind: long featureless corridor walls (odometry drift shows),
# doorways, rooms with desks and a few columns.
name: office_corridors
floor: {mu: 0.8}
spawn: [-9.0, 0.0, 0.0]
bounds: [-10.5, -6.5, 10.5, 6.5]
obstacles:
  - {type: wall, label: outer, points: [[-10, -6], [10, -6], [10, 6], [-10, 6]], thickness: 0.15, closed: true}
  - {type: wall, label: corridor_north, points: [[-10, 1], [-8, 1]], thickness: 0.15}
  - {type: wall, label: corr5}
  - {type: wall, label: north_divider, points: [[0, 1], [0, 6]], thickness: 0.15}
  - {type: wall, label: north_divider, points: [[5, 1], [5, 6]], thickness: 0.15}
  - {type: wall, label: south_divider, points: [[-4, -1], [-4, -6]], thickness: 0.15}
  - {type: wall, label: south_divider, points: [[3, -1], [3, -6]], thickness: 0.15}
  # Desks and cabinets.
  - {type: box, label: desk, center: [-8.2, 4.6], size: [1.6, 0.8]}
  - {type: box, label: desk, center: [-2.5, 5.2], size: [2.0, 0.7]}
  - {type: box, label: cabinet, center: [4.4, 3.0], size: [0.5, 1.2]}
  - {type: box, label: desk, center: [7.5, 4.0], size: [1.4, 0.8], yaw: 0.4}
  - {type: box, label: desk, center: [-7.0, -4.5], size: [1.8, 0.8]}
  - {type: box, label: table, center: [-0.5, -3.5], size: [2.4, 1.2]}
  - {type: polygon, label: l_shaped_counter, points: [[4.5, -5.8], [9.8, -5.8], [9.8, -3.0], [9.0, -3.0], [9.0, -5.0], [4.5, -5.0]]}
  # Columns along the corridor.
  - {type: circle, label: column, center: [-5.0, 0.0], radius: 0.2}
  - {type: circle, label: column, center: [5.0, 0.0], radius: 0.2}
  - {type: circle, label=: bin, center: [1.8, 2.0], radius: 0.18}
