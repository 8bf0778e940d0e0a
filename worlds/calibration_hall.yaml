# calibration_hall: a 30 m x 30 m open hall for the calibration experiments. A 10 m wide tile
# floor in the middle (room for 10 m straight runs and for UMBmark's 4 m squares both ways from the
# spawn), and 24 m lanes of carpet, ice and Gazebo's Lab III friction beside it. The walls stay
# beyond the LiDAR's 3.5 m from the spawn.
name: calibration_hall
floor: {mu: 0.8}                 # tile: the default everywhere outside the zones below
spawn: [-5.0, 0.0, 0.0]          # a 10 m run along +x ends at (5, 0), still on tile
bounds: [-15.5, -15.5, 15.5, 15.5]
obstacles:
  - {type: wall, label: hall, points: [[-15, -15], [15, -15], [15, 15], [-15, 15]], thickness: 0.2, closed: true}
surfaces:
  # Carpet grips a little less than tile for a rubber tyre and drags more on the casters.
  - {name: carpet, mu: 0.5, polygon: [[-12, 5], [12, 5], [12, 10], [-12, 10]]}
  # Ice (or a polished, wet floor): the slip experiment's lane.
  - {name: ice, mu: 0.05, polygon: [[-12, -10], [12, -10], [12, -5], [-12, -5]]}
  # The Lab III Gazebo model's effective wheel friction (mu = 0.1 on the wheels and casters).
  - {name: gazebo_lab, mu: 0.1, polygon: [[-12, 11], [12, 11], [12, 14], [-12, 14]]}
