# TurtleBot3 Waffle Pi. Sources: ROBOTIS OpenCR firmware (turtlebot3_waffle.h), the noetic URDF
# (turtlebot3_waffle_pi.urdf.xacro) and the Gazebo xacro; see ../shared/reference/turtlebot3.md.
name: waffle_pi
# Truth: what the wheels really are. Equal here; set them apart with --set to study the bias.
wheel_radius_left: 0.033       # m (firmware WHEEL_RADIUS; URDF cylinder r 0.033)
wheel_radius_right: 0.033      # m
wheel_separation: 0.287        # m (firmware WHEEL_SEPARATION; the URDF's +-0.144 gives 0.288)
wheel_width: 0.018             # m (URDF cylinder length)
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
# The real robot has two ball casters (a steel ball in a plastic socket); Gazebo's model has fixed
# sliding blocks instead: caster_type: sliding with caster_friction 0.1 reproduces it.
caster_type: ball
caster_rolling_resistance: 0.02   # ball in socket on a hard floor, 0.01-0.05 (the floor adds its own)
caster_friction: 0.1           # sliding casters only: the Gazebo blocks' mu
stiction_speed: 0.002          # m/s: numerical regularisation of the contacts near rest (results do not depend on it)
# What the robot's software believes (inverse kinematics and odometry).
nominal: {wheel_radius: 0.033, wheel_separation: 0.287}
mass: 1.554                    # kg, URDF total (base 1.3729 + wheels + casters + LiDAR)
yaw_inertia: 1.4612727e-02     # kg m^2, URDF base_link izz
center_of_mass: [-0.064, 0.0]   # m in base_link: the chassis box centre (URDF collision box at x = -0.064); puts 36 % of the weight on the casters
# Costmap footprint (turtlebot3_navigation costmap_common_params_waffle_pi.yaml), wheels included.
footprint: [[-0.205, -0.155], [0.077, -0.155], [0.077, 0.155], [-0.205, 0.155]]
casters: [[-0.177, -0.064], [-0.177, 0.064]]   # the ball casters (the URDF places its sliding blocks here)
motor:
  max_wheel_speed: 8.063       # rad/s: 77 rpm, the Waffle Pi firmware cap at 12 V
  max_torque: 3.0              # N m: XM430-W210 stall torque at 12 V (Gazebo uses 10)
  max_acceleration: 30.3       # rad/s^2: Gazebo wheelAcceleration 1 m/s^2 at r = 0.033
  gain: 0.5                    # N m per rad/s: a stiff velocity servo, as a Dynamixel in velocity mode
  integral_gain: 5.0           # N m per rad: the servo's integral action (0.1 s time constant)
  speed_noise: 0.004           # relative std of the servo's speed (about one 0.229 rpm velocity unit at 60 rpm)
  speed_noise_time: 0.1        # s: its correlation time
encoder:
  ticks_per_rev: 4096          # firmware TICK2RAD 0.001533981 = 2 pi / 4096
  rate_hz: 30                  # DRIVE_INFORMATION_PUBLISH_FREQUENCY
  random_phase: true           # each run starts each wheel at a random angle within a tick
lidar:                         # LDS-01 (HLS-LFCD-LDS)
  mount: [-0.064, 0.0, 0.0]    # base_scan in base_link, 0.132 m above the floor
  beams: 360                   # 1 degree, counter-clockwise from angle_min
  angle_min: 0.0
  range_min: 0.12
  range_max: 3.5
  rate_hz: 5                   # 300 rpm
  noise: gaussian              # none | gaussian | datasheet
  noise_stddev: 0.01           # m, the Gazebo sensor's stddev
  no_return: inf               # inf (REP 117, Gazebo) | zero (the real LDS-01 driver)
imu:                           # the OpenCR board's MPU-9250 gyro, about the vertical axis
  rate_hz: 200                 # IMU_PUBLISH_FREQUENCY
  gyro_noise_density: 1.745e-4 # rad/s/sqrt(Hz): the datasheet's 0.01 deg/s/sqrt(Hz)
  gyro_bias_stddev: 3.5e-4     # rad/s: the residual after the firmware's start-up calibration (0.02 deg/s), drawn once a run
