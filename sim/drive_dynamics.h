// The differential drive's dynamics as pure functions: two wheels with their own radius, spin
// and velocity-servo motor, casters, and regularised Coulomb friction at every ground contact.
//
// State: the chassis centre-of-mass velocity (world frame), its yaw rate, and the two wheel
// speeds.
//
// Tyres: a saturating linear tyre model in slip ratio and slip angle, its stiffnesses normalised
// by the load (Pacejka, "Tire and Vehicle Dynamics", 3rd ed. 2012, sec. 1.3 and 3.2; the
// friction ellipse of combined slip, sec. 4.3). With the contact point's velocity v (wheel axes:
// x along the wheel's heading) and the rim's horizontal speed r_e omega cos(phi) (phi: the floor's
// slope under the wheel), the sliding velocity is sigma = (v_x - r_e omega cos phi, v_y) and
//   kappa = -sigma_x / d,  tan(alpha) = -sigma_y / d,  d = sqrt((v_x^2 + (r_e omega)^2) / 2 +
//   v_s^2) k = (C_x kappa, C_y tan(alpha))                  (force per unit load the slip asks for)
//   F = mu N tanh(|k| / mu) k / |k|                  (~ N k while |k| << mu; at most mu N)
// so the creep is a slip RATIO, F_x / (C_x N), the same at any speed; d is the mean of the two
// speeds, kept above the regularisation speed v_s (robot.stiction_speed) only near rest. The
// reaction -r_e F_x and the rolling-resistance torque -c_rr N r_e tanh(r_e omega / v_s) act on the
// wheel. The effective rolling radius r_e = r - delta / 3 drops with the tyre's deflection
// delta = N / k_radial (Wong, "Theory of Ground Vehicles", 4th ed. 2008, sec. 1.3). A wheel that
// spins faster than the ground passes under it (traction slip) pushes the robot; its encoder
// over-counts the distance travelled.
//
// Casters: ball casters roll in any direction against a rolling resistance c N (the ball in its
// socket plus the floor's share), as regularised Coulomb friction; Gazebo's sliding blocks slide
// against min(caster_friction, mu) N.
//
// Normal loads come from the static weight distribution over the wheels and casters (no load
// transfer: the floor is flat and the robot is light and slow).
//
// The forces are stiff (C_x N / v_s near rest against a light wheel: an explicit step would need
// under 0.1 ms), so each step is backward Euler, u = u0 + dt f(u), solved to kDriveToleranceMps
// by damped Newton iterations: stable for any dt, and a robot at rest stays exactly at rest.
#ifndef ODOLAB_SIM_DRIVE_DYNAMICS_H_
#define ODOLAB_SIM_DRIVE_DYNAMICS_H_

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <vector>

#include "sim/geometry.h"
#include "sim/robot_spec.h"

namespace odolab::sim {

inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;

// The tolerance each step's velocities are solved to (the residual's largest component, wheel
// speeds times their radius, yaw rate times 0.1 m): 1e-7 m/s. An error that lasts one step moves
// the robot by 5e-10 m at 5 ms, 5 um over a 10 m run even if every step erred the same way, a
// tenth of an encoder tick (50 um); backward Euler's own error is some 1e-4 m/s a step while the
// servos' noise drives the wheels. 1e-9 cost 1.2x as much for the same results but for rounding
// (the radius experiment's bias over 200 trials agreed to 2.5e-8 of itself).
inline constexpr double kDriveToleranceMps = 1e-7;

// The fixed physical model of one robot, derived from its RobotSpec.
struct DriveModel {
  double mass_kg = 0.0;
  double yaw_inertia_kgm2 = 0.0;             // about the centre of mass
  Vec2 com_body{0.0, 0.0};                   // centre of mass in base_link
  std::array<double, 2> wheel_radius_m{};    // effective rolling radii under the static loads
  std::array<Vec2, 2> wheel_contact_body{};  // mean contact points in base_link: (0, +-b/2)
  std::array<double, 2> wheel_normal_n{};
  double wheel_inertia_kgm2 = 0.0;
  double longitudinal_stiffness = 10.0;  // C_x, per unit slip ratio, normalised by load
  double cornering_stiffness = 8.0;      // C_y, per radian of slip angle, normalised by load
  double tyre_rolling_resistance = 0.0;  // c_rr of the tyre itself
  std::vector<Vec2> caster_body;
  double caster_normal_n = 0.0;  // per caster
  CasterType caster_type = CasterType::kBall;
  double caster_friction = 0.0;            // sliding casters
  double caster_rolling_resistance = 0.0;  // ball casters: the ball in its socket
  double stiction_speed_mps = 0.002;
  double servo_gain = 0.0;
  double servo_integral_gain = 0.0;
  double max_torque_nm = 0.0;
};

// Returns the effective rolling radius r - delta / 3 of a tyre of unloaded radius
// 'unloaded_radius_m' deflected by delta = 'normal_n' / 'radial_stiffness'.
double EffectiveRadius(double unloaded_radius_m, double normal_n, double radial_stiffness);

// Returns the model of 'robot' under gravity 'gravity_mps2'. Throws std::invalid_argument if
// the centre of mass lies outside the support of the wheels and casters (a negative load).
DriveModel MakeDriveModel(const RobotSpec& robot, double gravity_mps2 = 9.81);

// The wheel speeds sit at a 16-byte boundary: StepDrive's result is then written with one
// 16-byte store for them and Simulator::Step's copy reads them with one 16-byte load, which is
// forwarded from the store (unaligned, the read spanned two stores and waited for both; 1.07x).
struct DriveState {
  Vec2 com_velocity{0.0, 0.0};                      // m/s, world frame
  double yaw_rate = 0.0;                            // rad/s
  alignas(16) std::array<double, 2> wheel_speed{};  // rad/s, positive rolls the robot forward
};

// What the step depends on besides the state.
struct DriveInputs {
  double yaw_rad = 0.0;                       // chassis heading
  std::array<double, 2> wheel_setpoint{};     // servo goal speeds, rad/s
  std::array<double, 2> servo_integral_nm{};  // the servos' integral torques (updated explicitly)
  std::array<double, 2> wheel_mu{};           // floor friction under each wheel
  std::vector<double> caster_mu;              // floor friction under each caster
  std::array<double, 2> wheel_rolling{};      // the floor's rolling resistance under each wheel
  std::vector<double> caster_rolling;         // ... and under each caster
  std::array<double, 2> wheel_lateral_m{};    // the contact patch's offset across the tyre, m
  std::array<double, 2> wheel_slope_cos{1.0, 1.0};  // cos of the floor's slope under each wheel
};

// Wheel w's contact point in base_link: the model's point moved across the tyre by the inputs'
// offset. Built from its two coordinates (adding a Vec2(0, offset) temporary gives the same
// values, but its two scalar stores and one vector load stall store-to-load forwarding: the
// calibration step ran 1.075x faster without it).
inline Vec2 WheelContactBody(const DriveModel& model, const DriveInputs& inputs, int w) {
  return {model.wheel_contact_body[w].x(),
          model.wheel_contact_body[w].y() + inputs.wheel_lateral_m[w]};
}

// The forces of one evaluation, for tests and diagnostics.
struct DriveForces {
  std::array<Vec2, 2> wheel_force_body{};  // ground on tyre, base_link axes
  std::array<double, 2> motor_torque{};
  std::array<double, 2> slip_speed{};  // r * omega - contact velocity along the wheel, m/s
};

// The Newton matrix (I - dt J) of an earlier step, kept between steps: the forces' Jacobian
// changes slowly while the robot drives, and a stale one still converges to the same
// solution (it is refreshed whenever an iteration fails to reduce the residual, and at least
// every kMaxAge steps). It is kept inverted (by partial-pivoting LU, once per refresh): each
// iteration's solve is then a matrix-vector product, 25 independent products in place of the
// triangular solves' chain of five divisions. Opaque to callers; one per simulated robot.
struct NewtonCache {
  static constexpr int kMaxAge = 16;
  bool valid = false;
  int age = 0;
  double dt_s = 0.0;
  Eigen::Matrix<double, 5, 5> inverse;  // of I - dt J
};

// Returns the state after 'dt_s' by backward Euler (see above). With a cache, the Newton matrix
// of an earlier step is reused while it works; the result agrees to the solver's tolerance.
DriveState StepDrive(const DriveModel& model, const DriveState& state, const DriveInputs& inputs,
                     double dt_s, NewtonCache* cache = nullptr);
// The same, with the heading's cosine and sine already taken: 'heading' must be
// (cos(inputs.yaw_rad), sin(inputs.yaw_rad)).
DriveState StepDrive(const DriveModel& model, const DriveState& state, const DriveInputs& inputs,
                     double dt_s, NewtonCache* cache, const Vec2& heading);

// Returns the forces at 'state' (explicit; for tests and diagnostics).
DriveForces EvaluateForces(const DriveModel& model, const DriveState& state,
                           const DriveInputs& inputs);

// Returns the accelerations [dvx, dvy, dyaw_rate, dwheel_l, dwheel_r] at 'state': what StepDrive
// evaluates (the chassis' velocity turned into base_link axes once, the forces summed there), and
// the plain reference (each contact's arm and velocity in the world frame, each force turned back
// into it), which it agrees with to rounding.
std::array<double, 5> DriveAccelerations(const DriveModel& model, const DriveState& state,
                                         const DriveInputs& inputs);
std::array<double, 5> DriveAccelerationsReference(const DriveModel& model, const DriveState& state,
                                                  const DriveInputs& inputs);
// DriveAccelerations evaluates the two wheels side by side (two lanes of one register, as the
// casters two by two); this is the same evaluation contact by contact, which it equals bit for
// bit.
std::array<double, 5> DriveAccelerationsScalar(const DriveModel& model, const DriveState& state,
                                               const DriveInputs& inputs);

// Returns tanh(x) / x (1 at 0), the friction curves' shape: for |x| < 1/8 (a tyre's creep, a
// servo's torque far from its limit: nearly every evaluation) by its Taylor series to the x^14
// term, whose remainder is below 2e-18, summed by Estrin's scheme (three levels of products
// instead of Horner's seven in a row); for |x| >= 22, 1 / |x|; else std::tanh(x) / x.
inline constexpr double kTanhIsOne = 22.0;
// The series in z = x^2 (for a double, or lane by lane for two of them in one register):
// tanh(x) / x = sum of 2^(2n+2) (2^(2n+2) - 1) B_(2n+2) x^(2n) / (2n+2)!.
template <typename T>
inline T TanhOverXSeries(T z) {
  constexpr double c0 = 1.0, c1 = -1.0 / 3.0, c2 = 2.0 / 15.0, c3 = -17.0 / 315.0;
  constexpr double c4 = 62.0 / 2835.0, c5 = -1382.0 / 155925.0, c6 = 21844.0 / 6081075.0;
  constexpr double c7 = -929569.0 / 638512875.0;
  const T z2 = z * z;
  const T low = (c0 + c1 * z) + (c2 + c3 * z) * z2;
  const T high = (c4 + c5 * z) + (c6 + c7 * z) * z2;
  return low + high * (z2 * z2);
}
inline double TanhOverX(double x) {
  const double z = x * x;
  if (z < 1.0 / 64.0) return TanhOverXSeries(z);
  // For |x| >= 22, 1 - tanh|x| < 2 exp(-44) is below half an ulp of 1, so tanh(x) rounds to +-1
  // exactly (glibc's tanh returns +-1 there without computing), and tanh(x) / x is 1 / |x|.
  if (std::abs(x) >= kTanhIsOne) return 1.0 / std::abs(x);
  return std::tanh(x) / x;
}

// Returns tanh(x): +-1 for |x| >= kTanhIsOne without a call (see TanhOverX), else std::tanh(x).
inline double Tanh(double x) {
  return std::abs(x) >= kTanhIsOne ? std::copysign(1.0, x) : std::tanh(x);
}

// Returns mu N tanh(|v| / v_s) along -v/|v|: regularised Coulomb friction against sliding 'v'.
Vec2 RegularizedFriction(const Vec2& sliding_velocity, double max_force, double stiction_speed);

// Returns the force of the ground on a tyre (wheel axes) whose contact point moves at
// 'contact_velocity' while its rim turns at horizontal speed 'rim_speed' (see above).
Vec2 TyreForce(const Vec2& contact_velocity, double rim_speed, double normal_n, double mu,
               double longitudinal_stiffness, double cornering_stiffness, double stiction_speed);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_DRIVE_DYNAMICS_H_
