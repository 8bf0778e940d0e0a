#include "sim/drive_dynamics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sim/lane_pair.h"

namespace odolab::sim {
namespace {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;

Vec2 Rotate(const Vec2& v, double c, double s) {
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The friction coefficient of caster k: a ball rolls against its resistance until that would
// exceed the floor's grip; a block slides.
double CasterCoefficient(const DriveModel& model, const DriveInputs& inputs, std::size_t k) {
  return model.caster_type == CasterType::kBall
             ? std::min(model.caster_rolling_resistance + inputs.caster_rolling[k],
                        inputs.caster_mu[k])
             : std::min(model.caster_friction, inputs.caster_mu[k]);
}

// The accelerations [dvx, dvy, dyaw_rate, dwheel_l, dwheel_r] at velocity 'u', plainly: each
// contact's lever arm and velocity in the world frame, each force turned back into it. The
// reference the fast evaluation below is tested against (DriveAccelerationsReference).
Vector5 AccelerationsReference(const DriveModel& model, const Vector5& u, const DriveInputs& inputs,
                               double c, double s, DriveForces* forces) {
  const Vec2 velocity(u[0], u[1]);
  const double yaw_rate = u[2];
  Vec2 total_force(0.0, 0.0);  // world
  double torque = 0.0;         // about the centre of mass
  Vector5 acceleration = Vector5::Zero();

  // The velocity of body point 'p_body' in base_link axes, and its lever arm (world) about the
  // centre of mass.
  const auto point_velocity_body = [&](const Vec2& p_body, Vec2& arm_world) {
    arm_world = Rotate(p_body - model.com_body, c, s);
    const Vec2 v_world(velocity.x() - yaw_rate * arm_world.y(),
                       velocity.y() + yaw_rate * arm_world.x());
    return Vec2(c * v_world.x() + s * v_world.y(), -s * v_world.x() + c * v_world.y());
  };
  const auto apply = [&](const Vec2& force_body, const Vec2& arm_world) {
    const Vec2 force_world = Rotate(force_body, c, s);
    total_force += force_world;
    torque += Cross(arm_world, force_world);
  };

  for (int w = 0; w < 2; ++w) {
    Vec2 arm;
    const Vec2 contact = WheelContactBody(model, inputs, w);
    const Vec2 v_contact = point_velocity_body(contact, arm);
    const double r = model.wheel_radius_m[w];
    const double rim_speed = r * u[3 + w] * inputs.wheel_slope_cos[w];
    const double normal = model.wheel_normal_n[w];
    const Vec2 force =
        TyreForce(v_contact, rim_speed, normal, inputs.wheel_mu[w], model.longitudinal_stiffness,
                  model.cornering_stiffness, model.stiction_speed_mps);
    apply(force, arm);
    // The torque limit saturates smoothly (tanh), as a motor's torque falls off toward stall; a
    // hard clamp would put a kink in the forces that Newton's method cannot cross.
    const double demand =
        model.servo_gain * (inputs.wheel_setpoint[w] - u[3 + w]) + inputs.servo_integral_nm[w];
    const double motor = demand * TanhOverX(demand / model.max_torque_nm);
    const double rolling = (model.tyre_rolling_resistance + inputs.wheel_rolling[w]) * normal * r *
                           std::tanh(r * u[3 + w] / model.stiction_speed_mps);
    acceleration[3 + w] = (motor - rolling - r * force.x()) / model.wheel_inertia_kgm2;
    if (forces != nullptr) {
      forces->wheel_force_body[w] = force;
      forces->motor_torque[w] = motor;
      forces->slip_speed[w] = rim_speed - v_contact.x();
    }
  }
  for (std::size_t k = 0; k < model.caster_body.size(); ++k) {
    Vec2 arm;
    const Vec2 v_contact = point_velocity_body(model.caster_body[k], arm);
    const double coefficient = CasterCoefficient(model, inputs, k);
    apply(RegularizedFriction(v_contact, coefficient * model.caster_normal_n,
                              model.stiction_speed_mps),
          arm);
  }
  acceleration[0] = total_force.x() / model.mass_kg;
  acceleration[1] = total_force.y() / model.mass_kg;
  acceleration[2] = torque / model.yaw_inertia_kgm2;
  return acceleration;
}

// What the evaluations of one step share, computed once per step: the heading's rotation, each
// contact's lever arm about the centre of mass (base_link axes) and its coefficients.
struct StepTerms {
  double c = 1.0, s = 0.0;
  struct Wheel {
    Vec2 arm{0.0, 0.0};     // contact point minus centre of mass, base_link
    double rim = 0.0;       // r cos(phi): the rim's horizontal speed per rad/s
    double normal = 0.0;    // N
    double inv_mu = 0.0;    // 1 / mu
    double rolling = 0.0;   // (c_rr + the floor's) N r
    double setpoint = 0.0;  // servo goal, rad/s
    double integral = 0.0;  // servo integral torque
  };
  std::array<Wheel, 2> wheels;
  // The model's constants as reciprocals: each evaluation multiplies instead of dividing.
  double inv_mass = 0.0, inv_yaw_inertia = 0.0, inv_wheel_inertia = 0.0, inv_max_torque = 0.0;
  double inv_stiction_speed = 0.0;
};

StepTerms MakeStepTerms(const DriveModel& model, const DriveInputs& inputs, double c, double s) {
  StepTerms terms;
  terms.c = c;
  terms.s = s;
  terms.inv_mass = 1.0 / model.mass_kg;
  terms.inv_yaw_inertia = 1.0 / model.yaw_inertia_kgm2;
  terms.inv_wheel_inertia = 1.0 / model.wheel_inertia_kgm2;
  terms.inv_max_torque = 1.0 / model.max_torque_nm;
  terms.inv_stiction_speed = 1.0 / model.stiction_speed_mps;
  for (int w = 0; w < 2; ++w) {
    StepTerms::Wheel& wheel = terms.wheels[w];
    const double r = model.wheel_radius_m[w];
    wheel.arm = WheelContactBody(model, inputs, w) - model.com_body;
    wheel.rim = r * inputs.wheel_slope_cos[w];
    wheel.normal = model.wheel_normal_n[w];
    wheel.inv_mu = 1.0 / inputs.wheel_mu[w];
    wheel.rolling = (model.tyre_rolling_resistance + inputs.wheel_rolling[w]) * wheel.normal * r;
    wheel.setpoint = inputs.wheel_setpoint[w];
    wheel.integral = inputs.servo_integral_nm[w];
  }
  return terms;
}

// TyreForce's force (see the header), from the slip's two components and 1 / mu: the speed scale
// d's square root and reciprocal run alongside the demand's norm, so the chain to the friction
// curve is one square root, one division and two products.
[[gnu::always_inline]] inline Vec2 TyreForceKernel(double vx, double vy, double rim_speed,
                                                   double normal_n, double inv_mu, double cx,
                                                   double cy, double stiction_speed) {
  const double sliding_x = vx - rim_speed;
  const double inv_d =
      1.0 / std::sqrt(0.5 * (vx * vx + rim_speed * rim_speed) + stiction_speed * stiction_speed);
  const double kx = cx * sliding_x;
  const double ky = cy * vy;
  const double scale = TanhOverX(std::sqrt(kx * kx + ky * ky) * (inv_d * inv_mu));
  const double f = -normal_n * scale * inv_d;
  return {f * kx, f * ky};
}

// RegularizedFriction's force, given 1 / v_s: tanh(x) / x -> 1 as x -> 0, the linear (viscous)
// regime below the stiction speed.
[[gnu::always_inline]] inline Vec2 FrictionKernel(const Vec2& sliding_velocity, double max_force,
                                                  double inv_stiction_speed) {
  const double scale = TanhOverX(sliding_velocity.norm() * inv_stiction_speed) * inv_stiction_speed;
  return -max_force * scale * sliding_velocity;
}

// The chassis' accelerations from the total force (base_link axes, turned back into the world
// frame) and torque.
struct ChassisAcceleration {
  double x, y, yaw;
};
[[gnu::always_inline]] inline ChassisAcceleration ChassisAccelerations(const StepTerms& terms,
                                                                       const Vec2& force,
                                                                       double torque) {
  return {(terms.c * force.x() - terms.s * force.y()) * terms.inv_mass,
          (terms.s * force.x() + terms.c * force.y()) * terms.inv_mass,
          torque * terms.inv_yaw_inertia};
}
void SetChassisAccelerations(const StepTerms& terms, const Vec2& force, double torque,
                             Vector5& acceleration) {
  const ChassisAcceleration a = ChassisAccelerations(terms, force, torque);
  acceleration[0] = a.x;
  acceleration[1] = a.y;
  acceleration[2] = a.yaw;
}

// The accelerations at velocity 'u' (AccelerationsReference's), in base_link axes: the chassis
// velocity is turned into them once, each contact's velocity is that plus the yaw rate across its
// arm, the forces and torques sum there (a cross product does not change under a rotation), and
// the total force is turned back once.
Vector5 Accelerations(const DriveModel& model, const StepTerms& terms, const Vector5& u,
                      const DriveInputs& inputs) {
  const double c = terms.c, s = terms.s;
  const double yaw_rate = u[2];
  const Vec2 v(c * u[0] + s * u[1], -s * u[0] + c * u[1]);  // the chassis, base_link axes
  Vec2 force(0.0, 0.0);                                     // base_link axes
  double torque = 0.0;
  Vector5 acceleration;
  for (int w = 0; w < 2; ++w) {
    const StepTerms::Wheel& wheel = terms.wheels[w];
    const double vx = v.x() - yaw_rate * wheel.arm.y();
    const double vy = v.y() + yaw_rate * wheel.arm.x();
    const double omega = u[3 + w];
    const Vec2 f = TyreForceKernel(vx, vy, wheel.rim * omega, wheel.normal, wheel.inv_mu,
                                   model.longitudinal_stiffness, model.cornering_stiffness,
                                   model.stiction_speed_mps);
    force += f;
    torque += Cross(wheel.arm, f);
    const double demand = model.servo_gain * (wheel.setpoint - omega) + wheel.integral;
    const double motor = demand * TanhOverX(demand * terms.inv_max_torque);
    const double rolling =
        wheel.rolling * Tanh(model.wheel_radius_m[w] * omega * terms.inv_stiction_speed);
    acceleration[3 + w] =
        (motor - rolling - model.wheel_radius_m[w] * f.x()) * terms.inv_wheel_inertia;
  }
  for (std::size_t k = 0; k < model.caster_body.size(); ++k) {
    const Vec2 arm = model.caster_body[k] - model.com_body;
    const Vec2 v_contact(v.x() - yaw_rate * arm.y(), v.y() + yaw_rate * arm.x());
    const double coefficient = CasterCoefficient(model, inputs, k);
    const Vec2 f =
        FrictionKernel(v_contact, coefficient * model.caster_normal_n, terms.inv_stiction_speed);
    force += f;
    torque += Cross(arm, f);
  }
  SetChassisAccelerations(terms, force, torque, acceleration);
  return acceleration;
}

// TanhOverX lane by lane: the series in both lanes at once where both take it, 1/|x| where both
// saturate, else each lane's own.
[[gnu::always_inline]] inline Pair TanhOverXPair(Pair x) {
  const Pair z = x * x;
  if (z[0] < 1.0 / 64.0 && z[1] < 1.0 / 64.0) return TanhOverXSeries(z);
  const Pair size = AbsPair(x);
  if (size[0] >= kTanhIsOne && size[1] >= kTanhIsOne) return 1.0 / size;
  return Pair{TanhOverX(x[0]), TanhOverX(x[1])};
}

// Tanh lane by lane: +-1 in both lanes at once where both saturate.
[[gnu::always_inline]] inline Pair TanhPair(Pair x) {
  if (std::abs(x[0]) >= kTanhIsOne && std::abs(x[1]) >= kTanhIsOne) {
    return Pair{std::copysign(1.0, x[0]), std::copysign(1.0, x[1])};
  }
  return Pair{Tanh(x[0]), Tanh(x[1])};
}

// Accelerations' force and torque sums: the contact forces (fx, fy) at arms (ax, ay), added in
// the scalar order (lane 0, then lane 1).
[[gnu::always_inline]] inline void AddPair(Pair fx, Pair fy, Pair ax, Pair ay, Vec2& force,
                                           double& torque) {
  for (int lane = 0; lane < 2; ++lane) {
    force += Vec2(fx[lane], fy[lane]);
    torque += ax[lane] * fy[lane] - ay[lane] * fx[lane];
  }
}

// The same evaluation with the two wheels side by side, two lanes of one register (and the
// casters two by two): every lane does the scalar evaluation's operations in its order, and IEEE
// sums, products, quotients and square roots round lane by lane, so the pair gives the scalar
// bits (DriveAccelerationsTest.ThePairedEvaluationIsTheScalarOneBitForBit) for half the square
// roots and divisions issued, the evaluation's cost (sim/lane_pair.h). The sums over the contacts
// stay scalar, in the scalar order.
[[gnu::always_inline]] inline Vector5 AccelerationsPaired(const DriveModel& model,
                                                          const StepTerms& terms, const Vector5& u,
                                                          const DriveInputs& inputs) {
  const double c = terms.c, s = terms.s;
  const double yaw_rate = u[2];
  const Vec2 v(c * u[0] + s * u[1], -s * u[0] + c * u[1]);  // the chassis, base_link axes
  Vec2 force(0.0, 0.0);                                     // base_link axes
  double torque = 0.0;
  Pair wheel;  // the wheels' angular accelerations
  const StepTerms::Wheel& left = terms.wheels[0];
  const StepTerms::Wheel& right = terms.wheels[1];
  const Pair yaw = Splat(yaw_rate);
  const Pair arm_x{left.arm.x(), right.arm.x()};
  const Pair arm_y{left.arm.y(), right.arm.y()};
  {
    // TyreForceKernel, lane by lane.
    const Pair vx = Splat(v.x()) - yaw * arm_y;
    const Pair vy = Splat(v.y()) + yaw * arm_x;
    const Pair omega{u[3], u[4]};
    const Pair rim_speed = Pair{left.rim, right.rim} * omega;
    const double stiction = model.stiction_speed_mps;
    const Pair sliding_x = vx - rim_speed;
    const Pair inv_d =
        1.0 / SqrtPair(0.5 * (vx * vx + rim_speed * rim_speed) + stiction * stiction);
    const Pair kx = model.longitudinal_stiffness * sliding_x;
    const Pair ky = model.cornering_stiffness * vy;
    const Pair inv_mu{left.inv_mu, right.inv_mu};
    const Pair scale = TanhOverXPair(SqrtPair(kx * kx + ky * ky) * (inv_d * inv_mu));
    const Pair f = -Pair{left.normal, right.normal} * scale * inv_d;
    const Pair fx = f * kx;
    const Pair fy = f * ky;
    AddPair(fx, fy, arm_x, arm_y, force, torque);
    const Pair demand = model.servo_gain * (Pair{left.setpoint, right.setpoint} - omega) +
                        Pair{left.integral, right.integral};
    const Pair motor = demand * TanhOverXPair(demand * terms.inv_max_torque);
    const Pair radius{model.wheel_radius_m[0], model.wheel_radius_m[1]};
    const Pair rolling =
        Pair{left.rolling, right.rolling} * TanhPair(radius * omega * terms.inv_stiction_speed);
    wheel = (motor - rolling - radius * fx) * terms.inv_wheel_inertia;
  }
  const std::size_t casters = model.caster_body.size();
  std::size_t k = 0;
  for (; k + 2 <= casters; k += 2) {
    // FrictionKernel, lane by lane.
    const Vec2 arm0 = model.caster_body[k] - model.com_body;
    const Vec2 arm1 = model.caster_body[k + 1] - model.com_body;
    const Pair ax{arm0.x(), arm1.x()};
    const Pair ay{arm0.y(), arm1.y()};
    const Pair sx = Splat(v.x()) - yaw * ay;
    const Pair sy = Splat(v.y()) + yaw * ax;
    const Pair max_force =
        Pair{CasterCoefficient(model, inputs, k), CasterCoefficient(model, inputs, k + 1)} *
        model.caster_normal_n;
    const Pair scale = TanhOverXPair(SqrtPair(sx * sx + sy * sy) * terms.inv_stiction_speed) *
                       terms.inv_stiction_speed;
    const Pair g = -max_force * scale;
    AddPair(g * sx, g * sy, ax, ay, force, torque);
  }
  for (; k < casters; ++k) {
    const Vec2 arm = model.caster_body[k] - model.com_body;
    const Vec2 v_contact(v.x() - yaw_rate * arm.y(), v.y() + yaw_rate * arm.x());
    const Vec2 f =
        FrictionKernel(v_contact, CasterCoefficient(model, inputs, k) * model.caster_normal_n,
                       terms.inv_stiction_speed);
    force += f;
    torque += Cross(arm, f);
  }
  // Stored as the vector operations on it read it, in 16-byte halves [0, 1] and [2, 3] and [4]
  // alone, so that each of their loads is forwarded from one store (sim/lane_pair.h).
  const ChassisAcceleration a = ChassisAccelerations(terms, force, torque);
  const Pair chassis{a.x, a.y};
  const Pair yaw_and_left{a.yaw, wheel[0]};
  Vector5 acceleration;
  std::memcpy(acceleration.data(), &chassis, sizeof chassis);
  std::memcpy(acceleration.data() + 2, &yaw_and_left, sizeof yaw_and_left);
  acceleration[4] = wheel[1];
  return acceleration;
}

Vector5 Pack(const DriveState& state) {
  Vector5 u;
  u << state.com_velocity.x(), state.com_velocity.y(), state.yaw_rate, state.wheel_speed[0],
      state.wheel_speed[1];
  return u;
}

}  // namespace

double EffectiveRadius(double unloaded_radius_m, double normal_n, double radial_stiffness) {
  return unloaded_radius_m - normal_n / radial_stiffness / 3.0;
}

Vec2 RegularizedFriction(const Vec2& sliding_velocity, double max_force, double stiction_speed) {
  return FrictionKernel(sliding_velocity, max_force, 1.0 / stiction_speed);
}

Vec2 TyreForce(const Vec2& contact_velocity, double rim_speed, double normal_n, double mu,
               double longitudinal_stiffness, double cornering_stiffness, double stiction_speed) {
  return TyreForceKernel(contact_velocity.x(), contact_velocity.y(), rim_speed, normal_n, 1.0 / mu,
                         longitudinal_stiffness, cornering_stiffness, stiction_speed);
}

std::array<double, 5> DriveAccelerations(const DriveModel& model, const DriveState& state,
                                         const DriveInputs& inputs) {
  const double c = std::cos(inputs.yaw_rad);
  const double s = std::sin(inputs.yaw_rad);
  const Vector5 a =
      AccelerationsPaired(model, MakeStepTerms(model, inputs, c, s), Pack(state), inputs);
  return {a[0], a[1], a[2], a[3], a[4]};
}

std::array<double, 5> DriveAccelerationsScalar(const DriveModel& model, const DriveState& state,
                                               const DriveInputs& inputs) {
  const double c = std::cos(inputs.yaw_rad);
  const double s = std::sin(inputs.yaw_rad);
  const Vector5 a = Accelerations(model, MakeStepTerms(model, inputs, c, s), Pack(state), inputs);
  return {a[0], a[1], a[2], a[3], a[4]};
}

std::array<double, 5> DriveAccelerationsReference(const DriveModel& model, const DriveState& state,
                                                  const DriveInputs& inputs) {
  const Vector5 a = AccelerationsReference(model, Pack(state), inputs, std::cos(inputs.yaw_rad),
                                           std::sin(inputs.yaw_rad), nullptr);
  return {a[0], a[1], a[2], a[3], a[4]};
}

DriveModel MakeDriveModel(const RobotSpec& robot, double gravity_mps2) {
  DriveModel model;
  model.mass_kg = robot.mass;
  model.yaw_inertia_kgm2 = robot.yaw_inertia;
  model.com_body = robot.center_of_mass;
  model.wheel_contact_body = {Vec2(0.0, 0.5 * robot.wheel_separation),
                              Vec2(0.0, -0.5 * robot.wheel_separation)};
  model.wheel_inertia_kgm2 = robot.wheel_inertia;
  model.caster_body = robot.casters;
  model.caster_type = robot.caster_type;
  model.caster_friction = robot.caster_friction;
  model.caster_rolling_resistance = robot.caster_rolling_resistance;
  model.longitudinal_stiffness = robot.tyre.longitudinal_stiffness;
  model.cornering_stiffness = robot.tyre.cornering_stiffness;
  model.tyre_rolling_resistance = robot.tyre.rolling_resistance;
  model.stiction_speed_mps = robot.stiction_speed;
  model.servo_gain = robot.motor.gain;
  model.servo_integral_gain = robot.motor.integral_gain;
  model.max_torque_nm = robot.motor.max_torque;

  // Static loads: the casters (taken as one support at their centroid) carry the share of the
  // weight that balances the moment of the centre of mass about the wheel axle (x = 0); the
  // wheels share the rest by the lever of the centre of mass across the track.
  const double weight = robot.mass * gravity_mps2;
  double caster_load = 0.0;
  if (!robot.casters.empty()) {
    Vec2 centroid(0.0, 0.0);
    for (const Vec2& c : robot.casters) centroid += c / static_cast<double>(robot.casters.size());
    caster_load = weight * robot.center_of_mass.x() / centroid.x();
  } else if (robot.center_of_mass.x() != 0.0) {
    throw std::invalid_argument("without casters the centre of mass must lie on the wheel axle");
  }
  const double wheel_load = weight - caster_load;
  const double left_share = 0.5 + robot.center_of_mass.y() / robot.wheel_separation;
  model.wheel_normal_n = {wheel_load * left_share, wheel_load * (1.0 - left_share)};
  model.caster_normal_n = robot.casters.empty() ? 0.0 : caster_load / robot.casters.size();
  if (caster_load < 0.0 || model.wheel_normal_n[0] < 0.0 || model.wheel_normal_n[1] < 0.0) {
    throw std::invalid_argument(
        "the centre of mass lies outside the wheels' and casters' support (a negative load)");
  }
  model.wheel_radius_m = {EffectiveRadius(robot.wheel_radius_left, model.wheel_normal_n[0],
                                          robot.tyre.radial_stiffness),
                          EffectiveRadius(robot.wheel_radius_right, model.wheel_normal_n[1],
                                          robot.tyre.radial_stiffness)};
  return model;
}

DriveForces EvaluateForces(const DriveModel& model, const DriveState& state,
                           const DriveInputs& inputs) {
  DriveForces forces;
  AccelerationsReference(model, Pack(state), inputs, std::cos(inputs.yaw_rad),
                         std::sin(inputs.yaw_rad), &forces);
  return forces;
}

DriveState StepDrive(const DriveModel& model, const DriveState& state, const DriveInputs& inputs,
                     double dt_s, NewtonCache* cache) {
  return StepDrive(model, state, inputs, dt_s, cache,
                   Vec2(std::cos(inputs.yaw_rad), std::sin(inputs.yaw_rad)));
}

DriveState StepDrive(const DriveModel& model, const DriveState& state, const DriveInputs& inputs,
                     double dt_s, NewtonCache* cache, const Vec2& heading) {
  const double c = heading.x();
  const double s = heading.y();
  const Vector5 u0 = Pack(state);
  const StepTerms terms = MakeStepTerms(model, inputs, c, s);
  // Backward Euler, u = u0 + dt f(u), solved by Newton's method from u0. Friction that opposes
  // sliding and a servo that opposes its error are dissipative, so backward Euler is stable for
  // any dt; a robot at rest with no command stays exactly at rest (g(u0) = 0, no iteration).
  // Scales: velocities are compared in m/s (wheel speeds times their radius, yaw rate times
  // 0.1 m), so one tolerance serves all.
  Vector5 scale;
  scale << 1.0, 1.0, 0.1, model.wheel_radius_m[0], model.wheel_radius_m[1];
  // The chord iterations cut the residual tens to a thousand times each, so a step of real
  // dynamics (the servos' noise, the floor's relief) takes two or three.
  constexpr double kToleranceMps = kDriveToleranceMps;
  constexpr int kMaxIterations = 50;
  Vector5 u = u0;
  Vector5 f = AccelerationsPaired(model, terms, u, inputs);
  Vector5 residual = u - u0 - dt_s * f;
  // The Jacobian of f by forward differences, each velocity perturbed by a small fraction of the
  // stiction speed (the scale on which the forces change).
  const double h = 1e-4 * model.stiction_speed_mps;
  // The inverse Newton matrix in use: the cache's (kept between steps), or a local one.
  Matrix5 local;
  Matrix5* inverse = cache != nullptr ? &cache->inverse : &local;
  bool have_system = false;
  if (cache != nullptr && cache->valid && cache->dt_s == dt_s &&
      cache->age < NewtonCache::kMaxAge) {
    have_system = true;
    ++cache->age;
  }
  // The matrix (a cached one, or one computed at an earlier iterate) is kept while it works: the
  // chord method. When an iteration reduces the residual less than kSlowRatio-fold, the Jacobian
  // is recomputed at the current iterate (full Newton: quadratic convergence), as the friction's
  // knee needs.
  constexpr double kSlowRatio = 0.25;
  bool recompute = !have_system;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    if (residual.cwiseProduct(scale).lpNorm<Eigen::Infinity>() < kToleranceMps) break;
    const double norm = residual.cwiseProduct(scale).norm();
    if (recompute) {
      Matrix5 jacobian;
      for (int k = 0; k < 5; ++k) {
        const double step = h / scale[k];
        Vector5 plus = u;
        plus[k] += step;
        jacobian.col(k) = (AccelerationsPaired(model, terms, plus, inputs) - f) / step;
      }
      const Matrix5 matrix = Matrix5::Identity() - dt_s * jacobian;
      *inverse = Eigen::PartialPivLU<Matrix5>(matrix).inverse();
      if (cache != nullptr) {
        cache->valid = true;
        cache->age = 0;
        cache->dt_s = dt_s;
      }
    }
    const Vector5 delta = *inverse * (-residual);
    // Damped step: halve it while it does not reduce the residual (the friction curve's knee can
    // make a full step overshoot).
    double fraction = 1.0;
    bool reduced = false;
    for (int halving = 0; halving < 30 && !reduced; ++halving, fraction *= 0.5) {
      const Vector5 trial = u + fraction * delta;
      const Vector5 trial_f = AccelerationsPaired(model, terms, trial, inputs);
      const Vector5 trial_residual = trial - u0 - dt_s * trial_f;
      const double trial_norm = trial_residual.cwiseProduct(scale).norm();
      if (trial_norm < norm) {
        u = trial;
        f = trial_f;
        residual = trial_residual;
        reduced = true;
        recompute = trial_norm > kSlowRatio * norm;
      }
    }
    if (!reduced) recompute = true;
  }
  DriveState out;
  out.com_velocity = {u[0], u[1]};
  out.yaw_rate = u[2];
  out.wheel_speed = {u[3], u[4]};
  return out;
}

}  // namespace odolab::sim
