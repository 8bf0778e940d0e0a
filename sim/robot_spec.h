// RobotSpec: a robot preset (worlds/robots/*.yaml): true wheel geometry, what the robot's software
// believes (nominal), body, motors, encoders and the LiDAR. Never changes during a run.
#ifndef ODOLAB_SIM_ROBOT_SPEC_H_
#define ODOLAB_SIM_ROBOT_SPEC_H_

#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/yaml_reader.h"
#include "sim/geometry.h"

namespace odolab::sim {

// The kinematic parameters the robot's software uses for inverse kinematics and odometry; they
// may differ from the truth, which is the point of calibration.
struct NominalKinematics {
  double wheel_radius = 0.033;      // m
  double wheel_separation = 0.287;  // m, wheel centre to wheel centre
  // Per-wheel radii, as a calibration (UMBmark) corrects them; both wheel_radius unless given.
  double wheel_radius_left = 0.033;   // m
  double wheel_radius_right = 0.033;  // m
};

// Each wheel's motor is a velocity servo, as a Dynamixel in velocity mode (a PI loop): the goal
// speed moves toward the commanded speed at most max_acceleration, and the torque
// gain * e + integral_gain * (integral of e), e = goal - speed, is capped at max_torque.
struct MotorSpec {
  double max_wheel_speed = 8.063;  // rad/s (77 rpm: the Waffle Pi firmware cap at 12 V)
  double max_torque = 3.0;         // N m at the wheel (XM430-W210 stall torque at 12 V)
  double max_acceleration = 30.3;  // rad/s^2 (Gazebo's wheelAcceleration 1 m/s^2 at r = 0.033)
  double gain = 0.5;               // N m per rad/s of speed error (a stiff servo)
  double integral_gain = 5.0;      // N m per rad of accumulated speed error (0.1 s time constant)
  // Servo noise: each wheel's goal speed is scaled by 1 + n(t), n a seeded Ornstein-Uhlenbeck
  // process of this relative standard deviation and correlation time (speed ripple of the
  // velocity loop and the supply). 0 turns it off.
  double speed_noise = 0.004;     // 1 (0.4 %: about one XM430 velocity unit, 0.229 rpm, at 60 rpm)
  double speed_noise_time = 0.1;  // s
};

struct EncoderSpec {
  int ticks_per_rev = 4096;  // ticks per wheel turn: TICK2RAD = 2 pi / 4096 in the firmware
  double rate_hz = 30.0;     // Hz: DRIVE_INFORMATION_PUBLISH_FREQUENCY
  // Each run starts each wheel at a seeded random angle within a tick (a real wheel is never
  // exactly on a tick boundary); false starts both on a boundary.
  bool random_phase = true;
};

// The tyres' contact model (sim/drive_dynamics.h). Stiffnesses are normalised by the load.
struct TyreSpec {
  double longitudinal_stiffness = 10.0;  // 1 per unit slip ratio (C_x / N)
  double cornering_stiffness = 8.0;      // 1 per radian of slip angle (C_alpha / N)
  double rolling_resistance = 0.01;      // 1: rolling-resistance torque / (N r) on a hard floor
  double radial_stiffness = 5.0e4;       // N/m: load / deflection
  // The contact patch wanders across the tyre's width (floor unevenness, tyre conicity): a
  // seeded smooth process over the distance rolled, this standard deviation and correlation
  // length, kept within the width. 0 turns it off.
  double contact_wander = 0.001;       // m
  double contact_wander_length = 1.0;  // m
};

enum class CasterType {
  kBall,     // a ball in a socket: rolls in any direction against a rolling resistance
  kSliding,  // Gazebo's model: fixed blocks sliding with friction caster_friction
};

enum class RangeNoise {
  kNone,
  kGaussian,   // range-independent, sigma = noise_stddev (Gazebo's LDS model: 0.01 m)
  kDatasheet,  // LDS-01 precision as sigma: 10 mm below 0.5 m, 3.5 % of range from 0.5 m
};

enum class NoReturn {
  kInfinity,  // +inf, REP 117 and the simulator convention
  kZero,      // 0.0, as the real LDS-01 driver publishes a missing return
};

struct LidarSpec {
  base::Pose2 mount{-0.064, 0.0, 0.0};       // m, m, rad: base_scan in base_link (Waffle Pi URDF)
  int beams = 360;                           // count, over a full turn, counter-clockwise
  double angle_min = 0.0;                    // rad, the first beam's angle in base_scan
  double range_min = 0.12;                   // m
  double range_max = 3.5;                    // m
  double rate_hz = 5.0;                      // Hz: revolutions per second (300 rpm)
  RangeNoise noise = RangeNoise::kGaussian;  // the range noise model (no unit)
  double noise_stddev = 0.01;                // m, for RangeNoise::kGaussian
  NoReturn no_return = NoReturn::kInfinity;  // the value a beam with no return reads

  double angle_increment() const;  // rad: one full turn / beams
  double time_increment() const;   // s between consecutive beams: 1 / (rate_hz * beams)
};

// The IMU's gyro about the vertical axis (the OpenCR board's MPU-9250; IMU_PUBLISH_FREQUENCY
// 200 Hz). A sample is the true mean yaw rate over its period plus a constant bias (the residual
// of the firmware's start-up calibration, drawn once a run) plus white noise of the given density
// (the datasheet's 0.01 deg/s/sqrt(Hz)): per sample, noise_density * sqrt(rate_hz).
struct ImuSpec {
  double rate_hz = 200.0;                // Hz
  double gyro_noise_density = 1.745e-4;  // rad/s/sqrt(Hz)
  double gyro_bias_stddev = 3.5e-4;      // rad/s (0.02 deg/s)
};

struct RobotSpec {
  std::string name;                   // the preset's name ("waffle_pi")
  std::string source;                 // the file it came from, for messages
  double wheel_radius_left = 0.033;   // m, true
  double wheel_radius_right = 0.033;  // m, true
  double wheel_separation = 0.287;    // m, true
  double wheel_width = 0.018;         // m
  double wheel_inertia = 1.0e-3;      // kg m^2 about the axle: wheel plus reflected gearmotor rotor
  TyreSpec tyre;
  CasterType caster_type = CasterType::kBall;
  double caster_rolling_resistance = 0.02;  // 1: ball casters, the ball in its socket
  double caster_friction = 0.1;             // 1: sliding casters' friction coefficient (<= mu)
  // m/s: the numerical regularisation of the contact forces near rest (Coulomb friction made
  // smooth over this speed; the slip ratio's denominator kept above it). Results do not depend
  // on it while it is well below the driving speeds.
  double stiction_speed = 0.002;
  NominalKinematics nominal;
  double mass = 1.554;                 // kg
  double yaw_inertia = 1.4612727e-02;  // kg m^2 about the centre of mass
  Vec2 center_of_mass{0.0, 0.0};       // m in base_link
  Polygon footprint;                   // m in base_link, collision outline
  std::vector<Vec2> casters;           // m in base_link, caster contacts
  MotorSpec motor;
  EncoderSpec encoder;
  LidarSpec lidar;
  ImuSpec imu;
};

// Parses the robot preset at 'path'. Throws base::InputError naming the file, line and key.
RobotSpec LoadRobotSpec(const std::string& path);

// Reads a robot from parsed YAML ('root' names its file): the loader behind the other two, and
// behind --set overrides.
RobotSpec RobotSpecFromYaml(const base::YamlValue& root);

// Parses robot YAML from 'text'; messages name 'file_label'.
RobotSpec ParseRobotSpec(const std::string& text, const std::string& file_label);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_ROBOT_SPEC_H_
