// The differential drive's dynamics as pure functions: two wheels with their own radius, spin
// and velocity-servo motor, casters, and regularised Coulomb friction at every ground contact.
//
// State: the chassis centre-of-mass velocity (world frame), its yaw rate, and the two wheel
// speeds. At each ground contact the sliding velocity sigma (for a wheel: the contact point's
// velocity minus the rim's, r * omega along the wheel's heading) gives a friction force
//   F = -mu N tanh(|sigma| / v_s) sigma / |sigma|
// which is Coulomb friction capped at mu N, made smooth over the stiction speed v_s (slip of a
// few mm/s), acting in any direction (a friction circle: longitudinal and lateral together).
// The reaction -r F_x acts on the wheel. A wheel spinning faster than the ground passes under it
// (traction slip) pushes the robot forward; its encoder over-counts the distance travelled.
//
// Normal loads come from the static weight distribution over the wheels and casters (no load
// transfer: the floor is flat and the robot is light and slow).
//
// The forces are stiff (mu N / v_s against a light wheel: an explicit step would need under
// 0.1 ms), so each step is backward Euler, u = u0 + dt f(u), solved to 1e-11 m/s by damped
// Newton iterations: stable for any dt, and a robot at rest stays exactly at rest.
#ifndef ODOLAB_SIM_DRIVE_DYNAMICS_H_
#define ODOLAB_SIM_DRIVE_DYNAMICS_H_

#include <array>
#include <vector>

#include "sim/geometry.h"
#include "sim/robot_spec.h"

namespace odolab::sim {

inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;

// The fixed physical model of one robot, derived from its RobotSpec.
struct DriveModel {
  double mass_kg = 0.0;
  double yaw_inertia_kgm2 = 0.0;  // about the centre of mass
  Vec2 com_body{0.0, 0.0};        // centre of mass in base_link
  std::array<double, 2> wheel_radius_m{};
  std::array<Vec2, 2> wheel_contact_body{};  // contact points in base_link: (0, +-b/2)
  std::array<double, 2> wheel_normal_n{};
  double wheel_inertia_kgm2 = 0.0;
  std::vector<Vec2> caster_body;
  double caster_normal_n = 0.0;  // per caster
  double caster_friction = 0.0;
  double stiction_speed_mps = 0.002;
  double servo_gain = 0.0;
  double servo_integral_gain = 0.0;
  double max_torque_nm = 0.0;
};

// Returns the model of 'robot' under gravity 'gravity_mps2'. Throws std::invalid_argument if
// the centre of mass lies outside the support of the wheels and casters (a negative load).
DriveModel MakeDriveModel(const RobotSpec& robot, double gravity_mps2 = 9.81);

struct DriveState {
  Vec2 com_velocity{0.0, 0.0};          // m/s, world frame
  double yaw_rate = 0.0;                // rad/s
  std::array<double, 2> wheel_speed{};  // rad/s, positive rolls the robot forward
};

// What the step depends on besides the state.
struct DriveInputs {
  double yaw_rad = 0.0;                       // chassis heading
  std::array<double, 2> wheel_setpoint{};     // servo goal speeds, rad/s
  std::array<double, 2> servo_integral_nm{};  // the servos' integral torques (updated explicitly)
  std::array<double, 2> wheel_mu{};           // floor friction under each wheel
  std::vector<double> caster_mu;              // floor friction under each caster
};

// The forces of one evaluation, for tests and diagnostics.
struct DriveForces {
  std::array<Vec2, 2> wheel_force_body{};  // ground on tyre, base_link axes
  std::array<double, 2> motor_torque{};
  std::array<double, 2> slip_speed{};  // r * omega - contact velocity along the wheel, m/s
};

// The Newton matrix (I - dt J) of an earlier step, kept between steps: the forces' Jacobian
// changes slowly while the robot drives, and a stale one still converges to the same
// solution (it is refreshed whenever an iteration fails to reduce the residual, and at least
// every kMaxAge steps). Opaque to callers; one per simulated robot.
struct NewtonCache {
  static constexpr int kMaxAge = 16;
  bool valid = false;
  int age = 0;
  double dt_s = 0.0;
  std::array<double, 25> matrix{};  // I - dt J, column-major
};

// Returns the state after 'dt_s' by backward Euler (see above). With a cache, the Newton matrix
// of an earlier step is reused while it works; the result agrees to the solver's tolerance.
DriveState StepDrive(const DriveModel& model, const DriveState& state, const DriveInputs& inputs,
                     double dt_s, NewtonCache* cache = nullptr);

// Returns the forces at 'state' (explicit; for tests and diagnostics).
DriveForces EvaluateForces(const DriveModel& model, const DriveState& state,
                           const DriveInputs& inputs);

// Returns mu N tanh(|v| / v_s) along -v/|v|: regularised Coulomb friction against sliding 'v'.
Vec2 RegularizedFriction(const Vec2& sliding_velocity, double max_force, double stiction_speed);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_DRIVE_DYNAMICS_H_
