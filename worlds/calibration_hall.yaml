# calibration_hall: a 30 m x 30 m open hall for the calibration experiments. Three 24 m lanes
# (tile, carpet, ice) leave room for 10 m straight runs with a ramp at both ends; in-place turns
# can be done anywhere on a lane. The hall walls stay far beyond the LiDAR's 3.5 m range from the
# lanes' centre lines... except near the ends, where they give the scans something to see.
name: calibration_hall
floor: {mu: 0.8}                 # tile: the default everywhere outside the zones below
spawn: [-5.0, 0.0, 0.0]          # a 10 m run along +x ends at (5, 0), still on tile
bounds: [-15.5, -15.5, 15.5, 15.5]
obstacles:
  - {type: wall, label: hall, points: [[-15, -15], [15, -15], [15, 15], [-15, 15]], thickness: 0.2, closed: true}
surfaces:
  # Carpet grips a little less than tile for a rubber tyre and drags more on the casters.
  - {name: carpet, mu: 0.5, polygon: [[-12, 4], [12, 4], [12, 9], [-12, 9]]}
  # Ice (or a polished, wet floor): the slip experiment's lane.
  - {name: ice, mu: 0.05, polygon: [[-12, -9], [12, -9], [12, -4], [-12, -4]]}
  # The Lab III Gazebo model's effective wheel friction (mu = 0.1 on the wheels and casters).
  - {name: gazebo_lab, mu: 0.1, polygon: [[-12, 10.5], [12, 10.5], [12, 14], [-12, 14]]}
