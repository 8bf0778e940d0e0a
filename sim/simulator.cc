#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "sim/encoder_sensor.h"
#include "sim/sensors.h"
#include "sim/value_noise.h"

namespace odolab::sim {
namespace {

// How far beyond the footprint's circumscribed circle a solid must be for the step to skip
// Box2D: the robot cannot reach it within one step at any speed it can drive.
constexpr double kContactMarginM = 0.05;

}  // namespace

Simulator::Simulator(const WorldSpec& world, const RobotSpec& robot, const SimOptions& options,
                     std::uint64_t seed, const std::optional<base::Pose2>& start)
    : Simulator(CompileModel(world, robot), options, seed, start) {}

Simulator::Simulator(std::shared_ptr<const Model> model, const SimOptions& options,
                     std::uint64_t seed, const std::optional<base::Pose2>& start)
    : model_(std::move(model)),
      robot_(model_->robot),
      drive_model_(model_->drive),
      options_(options),
      friction_(model_->world, seed),
      floor_(model_->world,
             0.5 * (model_->robot.wheel_radius_left + model_->robot.wheel_radius_right), seed),
      encoder_phase_(EncoderPhase(model_->robot.encoder, seed)),
      servo_rng_(seed, "servo"),
      lidar_(robot_.lidar, *model_->ray_caster),
      clearance_(*model_->ray_caster),
      wheel_surface_{SurfaceLookup(model_->world), SurfaceLookup(model_->world)},
      caster_surface_(model_->robot.casters.size(), SurfaceLookup(model_->world)),
      caster_mu_square_(model_->robot.casters.size()),
      sensors_(MakeSensors(*model_, options, seed)) {
  if (!(options_.dt_s > 0.0) || options_.dt_s > 1.0 / robot_.encoder.rate_hz ||
      options_.dt_s > 1.0 / options_.control_rate_hz ||
      options_.dt_s > 1.0 / robot_.lidar.rate_hz ||
      (options_.imu_enabled && options_.dt_s > 1.0 / robot_.imu.rate_hz)) {
    throw std::invalid_argument(
        "dt must be positive and no longer than one encoder, control, LiDAR and IMU period");
  }
  const base::Pose2 base = start.value_or(model_->world.spawn);
  RequireFreeStart(*model_, base, start.has_value());
  SetYaw(base.yaw_rad);
  com_position_ = base.Apply(robot_.center_of_mass);
  inputs_.caster_mu.assign(robot_.casters.size(), model_->world.floor_mu);
  inputs_.caster_rolling.assign(robot_.casters.size(), 0.0);
  Rng tyre_rng(seed, "tyre");
  for (std::uint64_t& s : wander_seed_) s = tyre_rng.NextU64();
  // The servo noise starts from its stationary distribution.
  for (double& n : servo_noise_) n = robot_.motor.speed_noise * servo_rng_.Normal();
  UpdateContactOffsets();
}

std::optional<Vec2> FootprintOverlap(const Model& model, const base::Pose2& pose) {
  Polygon footprint;
  for (const Vec2& p : model.robot.footprint) footprint.push_back(pose.Apply(p));
  return OverlapWithSolid(model.geometry, footprint);
}

std::string DescribeOverlap(const base::Pose2& pose, const Vec2& at) {
  char text[200];
  std::snprintf(text, sizeof text,
                "the robot's footprint at (%.3f, %.3f, %.3f) overlaps a solid at (%.3f, %.3f)",
                pose.x_m, pose.y_m, pose.yaw_rad, at.x(), at.y());
  return text;
}

void RequireFreeStart(const Model& model, const base::Pose2& pose, bool moved_from_spawn) {
  const std::optional<Vec2> at = FootprintOverlap(model, pose);
  if (!at) return;
  throw base::InputError(
      model.world.source, model.world.spawn_line, "spawn",
      DescribeOverlap(pose, *at) + (moved_from_spawn ? " (a start moved from the spawn)" : ""));
}

void Simulator::UpdateContactOffsets() {
  const TyreSpec& tyre = robot_.tyre;
  if (tyre.contact_wander == 0.0) {
    inputs_.wheel_lateral_m = {0.0, 0.0};
    return;
  }
  // Both wheels' 1D lattices side by side (ValueNoise1 in each lane, the same bits).
  const Pair wander = ValueNoise1Pair(
      wander_seed_, Pair{wheel_travel_m_[0], wheel_travel_m_[1]} / tyre.contact_wander_length,
      wander_squares_[0], wander_squares_[1]);
  for (int w = 0; w < 2; ++w) {
    inputs_.wheel_lateral_m[w] = std::clamp(tyre.contact_wander * wander[w],
                                            -0.5 * robot_.wheel_width, 0.5 * robot_.wheel_width);
  }
}

Simulator::~Simulator() = default;

Box2dWorld& Simulator::box2d() {
  if (!box2d_) {
    box2d_ = std::make_unique<Box2dWorld>(model_->geometry);
    box2d_->CreateRobot(robot_.footprint, robot_.mass, robot_.yaw_inertia, robot_.center_of_mass);
  }
  return *box2d_;
}

void Simulator::SetYaw(double yaw_rad) {
  yaw_rad_ = yaw_rad;
  yaw_cos_ = std::cos(yaw_rad);
  yaw_sin_ = std::sin(yaw_rad);
  yaw_wrapped_ = base::WrapAngle(yaw_rad);
}

base::EncoderSample Simulator::encoders() const {
  const int per_rev = robot_.encoder.ticks_per_rev;
  return {time_s_,
          EncoderTicks(wheel_angle_[kLeft], options_.initial_left_ticks, per_rev,
                       encoder_phase_[kLeft]),
          EncoderTicks(wheel_angle_[kRight], options_.initial_right_ticks, per_rev,
                       encoder_phase_[kRight])};
}

void Simulator::MotorControl(const base::Twist& command) {
  const double half_track = 0.5 * robot_.nominal.wheel_separation;
  double left =
      (command.linear_mps - command.angular_radps * half_track) / robot_.nominal.wheel_radius_left;
  double right =
      (command.linear_mps + command.angular_radps * half_track) / robot_.nominal.wheel_radius_right;
  // Keep the commanded curvature when a wheel would exceed the speed limit.
  const double largest = std::max(std::abs(left), std::abs(right));
  if (largest > robot_.motor.max_wheel_speed) {
    const double scale = robot_.motor.max_wheel_speed / largest;
    left *= scale;
    right *= scale;
  }
  wheel_target_ = {left, right};
}

const StepEvents& Simulator::Step(const base::Twist& command) {
  events_.Clear();
  const double dt = options_.dt_s;
  const double t0 = static_cast<double>(step_count_) * dt;
  const double t1 = static_cast<double>(step_count_ + 1) * dt;
  const base::Pose2 pose0 = pose();

  // Motor control ticks due at the start of this step; the servos' speed noise (a relative
  // Ornstein-Uhlenbeck process per wheel, exact over each control period and held between, so
  // its path does not depend on dt) advances with them.
  const MotorSpec& motor = robot_.motor;
  if (static_cast<double>(next_control_tick_) / options_.control_rate_hz < t1) {
    MotorControl(command);
    const double decay = std::exp(-1.0 / (options_.control_rate_hz * motor.speed_noise_time));
    const double kick = motor.speed_noise * std::sqrt(1.0 - decay * decay);
    while (static_cast<double>(next_control_tick_) / options_.control_rate_hz < t1) {
      ++next_control_tick_;
      if (motor.speed_noise > 0.0) {
        for (double& n : servo_noise_) n = decay * n + kick * servo_rng_.Normal();
      }
    }
  }

  // Servo goals ramp toward the targets at the acceleration limit.
  const double max_change = robot_.motor.max_acceleration * dt;
  for (int w = 0; w < 2; ++w) {
    wheel_setpoint_[w] +=
        std::clamp(wheel_target_[w] - wheel_setpoint_[w], -max_change, max_change);
  }

  std::array<double, 2> goal = wheel_setpoint_;
  for (int w = 0; w < 2; ++w) goal[w] *= 1.0 + servo_noise_[w];

  // The floor under each contact: friction, rolling resistance, and the slope under each wheel
  // along its heading.
  const base::Pose2 chassis{pose0.x_m, pose0.y_m, yaw_rad_};
  const Vec2 heading(yaw_cos_, yaw_sin_);
  const auto wheel_floor = [&](int w) {
    const Vec2 contact =
        chassis.Apply(WheelContactBody(drive_model_, inputs_, w), yaw_cos_, yaw_sin_);
    const Surface surface = wheel_surface_[w].At(contact);
    inputs_.wheel_mu[w] = friction_.Vary(surface.mu, contact, &wheel_mu_square_[w]);
    inputs_.wheel_rolling[w] = surface.rolling_resistance;
    return floor_.Slope(contact, heading, surface.tile_joints, &wheel_slope_squares_[w]);
  };
  // The two slopes as values, paired from registers: written into a Pair's lanes one by one and
  // read back as one vector, they stalled store-to-load forwarding (as DriveState's fields did).
  const double slope_left = wheel_floor(kLeft);
  const Pair slope{slope_left, wheel_floor(kRight)};
  const Pair slope_cos = 1.0 / SqrtPair(1.0 + slope * slope);  // each wheel's, side by side
  inputs_.wheel_slope_cos = {slope_cos[0], slope_cos[1]};
  for (std::size_t k = 0; k < robot_.casters.size(); ++k) {
    const Vec2 contact = chassis.Apply(robot_.casters[k], yaw_cos_, yaw_sin_);
    const Surface surface = caster_surface_[k].At(contact);
    inputs_.caster_mu[k] = friction_.Vary(surface.mu, contact, &caster_mu_square_[k]);
    inputs_.caster_rolling[k] = surface.rolling_resistance;
  }
  inputs_.yaw_rad = yaw_rad_;
  inputs_.wheel_setpoint = goal;
  // The servos' integral terms, explicitly (a slow loop), clamped against wind-up.
  for (int w = 0; w < 2; ++w) {
    inputs_.servo_integral_nm[w] =
        std::clamp(inputs_.servo_integral_nm[w] +
                       drive_model_.servo_integral_gain * (goal[w] - drive_.wheel_speed[w]) * dt,
                   -drive_model_.max_torque_nm, drive_model_.max_torque_nm);
  }

  // Wheels and chassis velocities, implicitly; then positions with the new velocities.
  const std::array<double, 2> angle0 = wheel_angle_;
  drive_ = StepDrive(drive_model_, drive_, inputs_, dt, &newton_cache_, heading);
  {
    // Both wheels side by side, stored as whole pairs: the contact wander reads the travel back
    // as one vector, which lane-by-lane stores would stall.
    const Pair turned = Pair{drive_.wheel_speed[0], drive_.wheel_speed[1]} * dt;
    const Pair angle = Pair{wheel_angle_[0], wheel_angle_[1]} + turned;
    const Pair travel =
        Pair{wheel_travel_m_[0], wheel_travel_m_[1]} +
        AbsPair(turned) * Pair{drive_model_.wheel_radius_m[0], drive_model_.wheel_radius_m[1]};
    wheel_angle_ = {angle[0], angle[1]};
    wheel_travel_m_ = {travel[0], travel[1]};
  }
  UpdateContactOffsets();
  // Our own double-precision integration; near a solid Box2D steps too, and where the chassis
  // touched something its (single-precision) result, with the contact resolved, is taken.
  const double yaw_before = yaw_rad_;
  com_position_ += drive_.com_velocity * dt;
  SetYaw(yaw_rad_ + drive_.yaw_rate * dt);
  const double reach =
      model_->footprint_radius_m + drive_.com_velocity.norm() * dt + kContactMarginM;
  if (clearance_.AnySolidNear({pose0.x_m, pose0.y_m}, reach)) {
    const Box2dWorld::RobotBodyState after =
        box2d().StepRobot({pose0, drive_.com_velocity, drive_.yaw_rate}, dt);
    if (after.touching) {
      ++contact_steps_;
      last_contact_ = ContactEvent{t1, after.contact_point, after.base};
      if (!first_contact_) first_contact_ = last_contact_;
      SetYaw(yaw_before + base::WrapAngle(after.base.yaw_rad - yaw_before));
      com_position_ = after.base.Apply(robot_.center_of_mass);
      drive_.com_velocity = after.com_velocity;
      drive_.yaw_rate = after.yaw_rate;
    }
  }
  ++step_count_;
  time_s_ = t1;
  const base::Pose2 pose1 = pose();

  // The sensors, on the motion of the step.
  StepMotion motion;
  motion.t0_s = t0;
  motion.t1_s = t1;
  motion.dt_s = dt;
  motion.pose0 = pose0;
  motion.pose1 = pose1;
  motion.wheel_angle0_rad = angle0;
  motion.wheel_angle1_rad = wheel_angle_;
  for (const std::unique_ptr<Sensor>& sensor : sensors_) sensor->Step(motion, events_);
  return events_;
}

}  // namespace odolab::sim
