world: empty
robot: burger
seed: 3
path: [[0.5, 0.0], [0.5, 0.5]]
controller: {speed_mps: 0.15, steer_by: truth}
mapper: {preset: lab, pose_source: truth, resolution: 0.02, obstacle_side: past_hit}
set: {floor.mu: 0.1, robot.wheel_radius_left: 0.0329}
