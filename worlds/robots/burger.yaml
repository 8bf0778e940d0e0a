# TurtleBot3 Burger. Sources: ROBOTIS OpenCR firmware (turtlebot3_burger.h), the noetic URDF
# (turtlebot3_burger.urdf.xacro); see ../shared/reference/turtlebot3.md.
name: burger
wheel_radius_left: 0.033       # m
wheel_radius_right: 0.033      # m
wheel_separation: 0.160        # m (firmware WHEEL_SEPARATION; URDF wheels at +-0.080)
wheel_width: 0.018             # m
wheel_inertia: 1.0e-3          # kg m^2 about the axle: wheel + reflected gearmotor rotor (estimate)
# Tyres: a saturating linear model in slip ratio and slip angle, stiffnesses per unit load (see
# README "Physics"; the sources and plausible ranges are listed there).
tyre:
  longitudinal_stiffness: 10   # 1 per unit slip ratio (C_x / N; car tyres 10-30, small solid rubber 5-15)
  cornering_stiffness: 8       # 1 per rad (C_alpha / N; car tyres 5-20)
  rolling_resistance: 0.01     # rolling-resistance torque / (N r): rubber on a hard floor, 0.005-0.02
  radial_stiffness: 5.0e4      # N/m: the thin rubber tread on a rigid rim, 2e4-2e5
  contact_wander: 0.001        # m: the contact patch's wander across the 18 mm tread (std)
  contact_wander_length: 1.0   # m rolled: its correlation length
# The real robot has one ball caster (a steel ball in a plastic socket); Gazebo's model has fixed
# sliding blocks instead: caster_type: sliding with caster_friction 0.1 reproduces it.
caster_type: ball
caster_rolling_resistance: 0.02   # ball in socket on a hard floor, 0.01-0.05 (the floor adds its own)
caster_friction: 0.1           # sliding casters only: the Gazebo blocks' mu
stiction_speed: 0.002          # m/s: numerical regularisation of the contacts near rest (results do not depend on it)
nominal: {wheel_radius: 0.033, wheel_separation: 0.160}
mass: 1.002                    # kg, URDF total (base 0.8257 + wheels + caster + LiDAR)
yaw_inertia: 2.0064271e-03     # kg m^2, URDF base_link izz
center_of_mass: [-0.032, 0.0]   # m in base_link: the chassis box centre (URDF collision box at x = -0.032); puts 40 % of the weight on the caster
# Costmap footprint (costmap_common_params_burger.yaml).
footprint: [[-0.105, -0.105], [0.041, -0.105], [0.041, 0.105], [-0.105, 0.105]]
casters: [[-0.081, 0.0]]       # the ball caster (the URDF places its sliding block here)
motor:
  max_wheel_speed: 6.388       # rad/s: 61 rpm, the Burger firmware cap at 12 V
  max_torque: 1.5              # N m: XL430-W250 stall torque at 12 V (unverified)
  max_acceleration: 30.3       # rad/s^2: Gazebo wheelAcceleration 1 m/s^2 at r = 0.033
  gain: 0.5                    # N m per rad/s: a stiff velocity servo, as a Dynamixel in velocity mode
  integral_gain: 5.0           # N m per rad: the servo's integral action (0.1 s time constant)
  speed_noise: 0.004           # relative std of the servo's speed (about one 0.229 rpm velocity unit at 60 rpm)
  speed_noise_time: 0.1        # s: its correlation time
encoder:
  ticks_per_rev: 4096
  rate_hz: 30
  random_phase: true           # each run starts each wheel at a random angle within a tick
lidar:
  mount: [-0.032, 0.0, 0.0]    # base_scan in base_link, 0.182 m above the floor
  beams: 360
  angle_min: 0.0
  range_min: 0.12
  range_max: 3.5
  rate_hz: 5
  noise: gaussian
  noise_stddev: 0.01
  no_return: inf
imu:                           # the OpenCR board's MPU-9250 gyro, about the vertical axis
  rate_hz: 200                 # IMU_PUBLISH_FREQUENCY
  gyro_noise_density: 1.745e-4 # rad/s/sqrt(Hz): the datasheet's 0.01 deg/s/sqrt(Hz)
  gyro_bias_stddev: 3.5e-4     # rad/s: the residual after the firmware's start-up calibration (0.02 deg/s), drawn once a run
