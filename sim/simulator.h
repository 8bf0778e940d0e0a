// Simulator: everything that changes during a run (the role of MuJoCo's mjData), advanced by a
// fixed step and reading no clock. What stays fixed is its Model (sim/model.h), compiled once
// and shared: the Simulator only reads it.
//
// Each Step(command) advances exactly options.dt_s and, on the schedule of real hardware:
//   - motor control (30 Hz, as the TurtleBot3 firmware): the latched twist command is turned
//     into wheel goal speeds with the robot software's NOMINAL radius and separation, scaled
//     down together if one would exceed the motor's speed limit;
//   - every step: each wheel's servo and ground contact (sim/drive_dynamics.h) and the chassis,
//     integrated in double precision; near a solid, Box2D resolves the contact (no tunnelling);
//   - then each of the robot's sensors (sim/sensors.h), which emit their messages into the
//     step's events at their own rates and exact times: encoder samples (30 Hz,
//     sim/encoder_sensor.h), the ground truth (with the encoders, sim/truth_sensor.h), LiDAR
//     revolutions (5 Hz, each beam from its own pose, sim/lidar_sensor.h).
//
// Non-systematic errors, each seeded: the floor's friction variation (sim/friction_field.h) and
// relief (sim/floor_profile.h), the tyres' contact-patch wander across their width, the servos'
// speed noise, and each encoder's phase within a tick (sim/encoder_sensor.h).
//
// Deterministic: the same seed and build give identical outputs. Randomness comes from the
// "lidar", "friction", "floor", "tyre", "servo" and "encoder" streams of the seed.
#ifndef ODOLAB_SIM_SIMULATOR_H_
#define ODOLAB_SIM_SIMULATOR_H_

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mapper/base/messages.h"
#include "sim/box2d_world.h"
#include "sim/contact_queries.h"
#include "sim/drive_dynamics.h"
#include "sim/floor_profile.h"
#include "sim/friction_field.h"
#include "sim/lidar.h"
#include "sim/model.h"
#include "sim/ray_caster.h"
#include "sim/rng.h"
#include "sim/robot_spec.h"
#include "sim/sensor.h"
#include "sim/sim_options.h"
#include "sim/step_events.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"

namespace odolab::sim {

// A contact of the chassis with a solid, as Box2D resolved it.
struct ContactEvent {
  double t_s = 0.0;      // the end of the step
  Vec2 point{0.0, 0.0};  // where (world frame)
  base::Pose2 pose;      // the robot's base_link pose then
};

// Returns a point where the robot's footprint at 'pose' overlaps a solid, if it does.
std::optional<Vec2> FootprintOverlap(const Model& model, const base::Pose2& pose);

// Throws base::InputError naming the world file's spawn line if the robot's footprint at 'pose'
// overlaps a solid ('moved_from_spawn': the pose is a start moved from the spawn, e.g. jittered).
void RequireFreeStart(const Model& model, const base::Pose2& pose, bool moved_from_spawn);

// "the robot's footprint at (x, y, yaw) overlaps a solid at (px, py)", for such messages.
std::string DescribeOverlap(const base::Pose2& pose, const Vec2& at);

class Simulator {
 public:
  // Starts the robot of 'model' at rest at 'start' (the world's spawn if absent). Throws
  // std::invalid_argument if the options cannot be simulated, and base::InputError (naming the
  // world's spawn line) if the robot would start inside a solid.
  Simulator(std::shared_ptr<const Model> model, const SimOptions& options, std::uint64_t seed,
            const std::optional<base::Pose2>& start = std::nullopt);
  // The same with a model compiled for this run alone.
  Simulator(const WorldSpec& world, const RobotSpec& robot, const SimOptions& options,
            std::uint64_t seed, const std::optional<base::Pose2>& start = std::nullopt);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Advances the simulation by options.dt_s with 'command' latched for motor control; returns
  // what the sensors emitted, valid until the next Step.
  const StepEvents& Step(const base::Twist& command);

  // Adds 'sensor' after the robot's own (sim/sensors.h): from the next Step on, its messages
  // follow theirs in the events.
  void AddSensor(std::unique_ptr<Sensor> sensor) { sensors_.push_back(std::move(sensor)); }

  double time_s() const { return time_s_; }
  // The true base_link pose now.
  base::Pose2 pose() const {
    const Vec2 base =
        com_position_ - base::Pose2::RotateBy(robot_.center_of_mass, yaw_cos_, yaw_sin_);
    return {base.x(), base.y(), yaw_wrapped_};
  }
  const DriveState& drive_state() const { return drive_; }
  // True wheel rotation since the start, radians (left, right).
  double wheel_angle_rad(int side) const { return wheel_angle_[side]; }
  // The encoder counters now.
  base::EncoderSample encoders() const;
  // Wheel goal speeds set by the last motor-control tick, rad/s.
  const std::array<double, 2>& wheel_targets() const { return wheel_target_; }
  // Steps in which Box2D resolved a contact with a solid.
  std::int64_t contact_steps() const { return contact_steps_; }
  // The first and the latest such contact, if any.
  const std::optional<ContactEvent>& first_contact() const { return first_contact_; }
  const std::optional<ContactEvent>& last_contact() const { return last_contact_; }

  const Model& model() const { return *model_; }
  const WorldSpec& world() const { return model_->world; }
  const RobotSpec& robot() const { return model_->robot; }
  const WorldGeometry& geometry() const { return model_->geometry; }
  const RayCaster& ray_caster() const { return *model_->ray_caster; }
  const FrictionField& friction() const { return friction_; }
  // The tyres' contact patches' offsets across their width now, m (left, right).
  const std::array<double, 2>& contact_offset_m() const { return inputs_.wheel_lateral_m; }
  const Lidar& lidar() const { return lidar_; }
  const SimOptions& options() const { return options_; }

 private:
  // Sets the tyres' contact offsets for the distance each wheel has rolled.
  void UpdateContactOffsets();
  // Sets the heading and its cosine and sine (taken once per step, for every use in it).
  void SetYaw(double yaw_rad);
  // Turns the latched command into wheel goal speeds (the firmware's inverse kinematics).
  void MotorControl(const base::Twist& command);
  // Returns the Box2D world, made on the first step near a solid: until then Box2D has never
  // stepped, so a world made now is in the state one made at the start would be.
  Box2dWorld& box2d();

  const std::shared_ptr<const Model> model_;
  const RobotSpec& robot_;         // model_->robot
  const DriveModel& drive_model_;  // model_->drive
  const SimOptions options_;
  std::unique_ptr<Box2dWorld> box2d_;
  FrictionField friction_;
  FloorProfile floor_;
  std::array<double, 2> encoder_phase_{};
  std::array<std::uint64_t, 2> wander_seed_{};
  Rng servo_rng_;
  Lidar lidar_;  // the LiDAR's measurement model, for lidar() (the LidarSensor has its own)
  // The per-step world queries' exact shortcuts (sim/contact_queries.h, sim/value_noise.h): the
  // chassis' clearance, and under each wheel and caster its surface, its friction noise's lattice
  // square and (wheels) the roughness slope's two.
  SolidClearance clearance_;
  std::array<SurfaceLookup, 2> wheel_surface_;
  std::vector<SurfaceLookup> caster_surface_;
  std::array<LatticeSquare, 2> wheel_mu_square_;
  std::vector<LatticeSquare> caster_mu_square_;
  std::array<std::array<LatticeSquare, 2>, 2> wheel_slope_squares_;
  std::array<LatticeSquare, 2> wander_squares_;  // the contact wander's 1D lattice, per wheel
  std::vector<std::unique_ptr<Sensor>> sensors_;
  StepEvents events_;

  // State.
  std::int64_t step_count_ = 0;
  double time_s_ = 0.0;
  Vec2 com_position_{0.0, 0.0};  // world
  double yaw_rad_ = 0.0;
  double yaw_cos_ = 1.0, yaw_sin_ = 0.0;  // of yaw_rad_, set with it (SetYaw)
  double yaw_wrapped_ = 0.0;              // base::WrapAngle(yaw_rad_), set with it
  DriveState drive_;
  std::array<double, 2> wheel_angle_{};
  std::array<double, 2> wheel_target_{};    // from motor control
  std::array<double, 2> wheel_setpoint_{};  // acceleration-limited servo goal
  std::array<double, 2> servo_noise_{};     // relative, the OU processes' state
  std::array<double, 2> wheel_travel_m_{};  // distance rolled by each wheel, either way
  DriveInputs inputs_;
  NewtonCache newton_cache_;
  std::int64_t next_control_tick_ = 0;
  std::int64_t contact_steps_ = 0;
  std::optional<ContactEvent> first_contact_, last_contact_;
};

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_SIMULATOR_H_
