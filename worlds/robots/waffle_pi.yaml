# TurtleBot3 Waffle Pi. Sources: ROBOTIS OpenCR firmware (turtlebot3_waffle.h), the noetic URDF
# (turtlebot3_waffle_pi.urdf.xacro) and the Gazebo xacro; see ../shared/reference/turtlebot3.md.
name: waffle_pi
# Truth: what the wheels really are. Equal here; set them apart with --set to study the bias.
wheel_radius_left: 0.033       # m (firmware WHEEL_RADIUS; URDF cylinder r 0.033)
wheel_radius_right: 0.033      # m
wheel_separation: 0.287        # m (firmware WHEEL_SEPARATION; the URDF's +-0.144 gives 0.288)
wheel_width: 0.018             # m (URDF cylinder length)
wheel_inertia: 1.0e-3          # kg m^2 about the axle: wheel + reflected gearmotor rotor (estimate)
caster_friction: 0.1           # sliding casters, as the Gazebo model's fixed caster blocks (mu 0.1)
stiction_speed: 0.002          # m/s: slip over which the tyre friction saturates (regularised Coulomb)
# What the robot's software believes (inverse kinematics and odometry).
nominal: {wheel_radius: 0.033, wheel_separation: 0.287}
mass: 1.554                    # kg, URDF total (base 1.3729 + wheels + casters + LiDAR)
yaw_inertia: 1.4612727e-02     # kg m^2, URDF base_link izz
center_of_mass: [-0.064, 0.0]   # m in base_link: the chassis box centre (URDF collision box at x = -0.064); puts 36 % of the weight on the casters
# Costmap footprint (turtlebot3_navigation costmap_common_params_waffle_pi.yaml), wheels included.
footprint: [[-0.205, -0.155], [0.077, -0.155], [0.077, 0.155], [-0.205, 0.155]]
casters: [[-0.177, -0.064], [-0.177, 0.064]]   # fixed sliding blocks in the URDF
motor:
  max_wheel_speed: 8.063       # rad/s: 77 rpm, the Waffle Pi firmware cap at 12 V
  max_torque: 3.0              # N m: XM430-W210 stall torque at 12 V (Gazebo uses 10)
  max_acceleration: 30.3       # rad/s^2: Gazebo wheelAcceleration 1 m/s^2 at r = 0.033
  gain: 0.5                    # N m per rad/s: a stiff velocity servo, as a Dynamixel in velocity mode
  integral_gain: 5.0           # N m per rad: the servo's integral action (0.1 s time constant)
encoder:
  ticks_per_rev: 4096          # firmware TICK2RAD 0.001533981 = 2 pi / 4096
  rate_hz: 30                  # DRIVE_INFORMATION_PUBLISH_FREQUENCY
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
