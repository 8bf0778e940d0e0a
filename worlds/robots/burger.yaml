# TurtleBot3 Burger. Sources: ROBOTIS OpenCR firmware (turtlebot3_burger.h), the noetic URDF
# (turtlebot3_burger.urdf.xacro); see ../shared/reference/turtlebot3.md.
name: burger
wheel_radius_left: 0.033       # m
wheel_radius_right: 0.033      # m
wheel_separation: 0.160        # m (firmware WHEEL_SEPARATION; URDF wheels at +-0.080)
wheel_width: 0.018             # m
wheel_inertia: 1.0e-3          # kg m^2 about the axle: wheel + reflected gearmotor rotor (estimate)
caster_friction: 0.1           # sliding casters, as the Gazebo model's fixed caster blocks (mu 0.1)
stiction_speed: 0.002          # m/s: slip over which the tyre friction saturates (regularised Coulomb)
nominal: {wheel_radius: 0.033, wheel_separation: 0.160}
mass: 1.002                    # kg, URDF total (base 0.8257 + wheels + caster + LiDAR)
yaw_inertia: 2.0064271e-03     # kg m^2, URDF base_link izz
center_of_mass: [-0.032, 0.0]   # m in base_link: the chassis box centre (URDF collision box at x = -0.032); puts 40 % of the weight on the caster
# Costmap footprint (costmap_common_params_burger.yaml).
footprint: [[-0.105, -0.105], [0.041, -0.105], [0.041, 0.105], [-0.105, 0.105]]
casters: [[-0.081, 0.0]]       # one fixed sliding caster in the URDF
motor:
  max_wheel_speed: 6.388       # rad/s: 61 rpm, the Burger firmware cap at 12 V
  max_torque: 1.5              # N m: XL430-W250 stall torque at 12 V (unverified)
  max_acceleration: 30.3       # rad/s^2: Gazebo wheelAcceleration 1 m/s^2 at r = 0.033
  gain: 0.5                    # N m per rad/s: a stiff velocity servo, as a Dynamixel in velocity mode
  integral_gain: 5.0           # N m per rad: the servo's integral action (0.1 s time constant)
encoder:
  ticks_per_rev: 4096
  rate_hz: 30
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
