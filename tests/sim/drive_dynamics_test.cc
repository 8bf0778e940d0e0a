// Tests for sim/drive_dynamics.h.
#include "sim/drive_dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/rng.h"
#include "sim/robot_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

class DriveDynamicsTest : public ::testing::Test {
 protected:
  DriveDynamicsTest()
      : robot_(LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi"))),
        model_(MakeDriveModel(robot_)) {
    inputs_.wheel_mu = {0.8, 0.8};
    inputs_.caster_mu.assign(robot_.casters.size(), 0.8);
    inputs_.caster_rolling.assign(robot_.casters.size(), 0.0);
  }
  RobotSpec robot_;
  DriveModel model_;
  DriveInputs inputs_;
};

TEST_F(DriveDynamicsTest, StaticLoadsBalanceTheWeight) {
  const double weight = robot_.mass * 9.81;
  const double casters = model_.caster_normal_n * robot_.casters.size();
  EXPECT_NEAR(model_.wheel_normal_n[kLeft] + model_.wheel_normal_n[kRight] + casters, weight, 1e-9);
  // Moments about the axle: the casters at x = -0.177 balance the centre of mass at x = -0.064.
  EXPECT_NEAR(casters * -0.177, weight * -0.064, 1e-9);
  EXPECT_DOUBLE_EQ(model_.wheel_normal_n[kLeft], model_.wheel_normal_n[kRight]);
}

// The evaluation StepDrive uses (base_link axes, the forces summed there) against the plain one
// (world frame, contact by contact), on random states and floors: creep, sliding on ice, turning
// in place, near rest; the servo near and at its torque limit. Each acceleration agrees to
// rounding of the largest term it sums.
TEST_F(DriveDynamicsTest, TheFastEvaluationIsThePlainOneToRounding) {
  Rng rng(21, "accelerations");
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    DriveState state;
    const double speed =
        rng.Uniform(0.0, 1.0) < 0.2 ? rng.Uniform(-0.01, 0.01) : rng.Uniform(-0.5, 0.5);
    const double heading = rng.Uniform(-M_PI, M_PI);
    state.com_velocity = speed * Vec2(std::cos(heading), std::sin(heading));
    state.yaw_rate = rng.Uniform(-3.0, 3.0);
    for (double& w : state.wheel_speed) w = rng.Uniform(-15.0, 15.0);
    DriveInputs inputs = inputs_;
    inputs.yaw_rad = rng.Uniform(-10.0, 10.0);
    for (int w = 0; w < 2; ++w) {
      inputs.wheel_mu[w] = rng.Uniform(0.03, 1.0);
      inputs.wheel_setpoint[w] = rng.Uniform(-8.0, 8.0);
      inputs.servo_integral_nm[w] = rng.Uniform(-0.5, 0.5);
      inputs.wheel_rolling[w] = rng.Uniform(0.0, 0.03);
      inputs.wheel_lateral_m[w] = rng.Uniform(-0.009, 0.009);
      inputs.wheel_slope_cos[w] = std::cos(rng.Uniform(-0.05, 0.05));
    }
    for (std::size_t k = 0; k < inputs.caster_mu.size(); ++k) {
      inputs.caster_mu[k] = rng.Uniform(0.03, 1.0);
      inputs.caster_rolling[k] = rng.Uniform(0.0, 0.03);
    }
    const std::array<double, 5> fast = DriveAccelerations(model_, state, inputs);
    const std::array<double, 5> plain = DriveAccelerationsReference(model_, state, inputs);
    // The scale of each sum: the largest force (mu N over the mass), torque or motor term.
    const double scale[5] = {9.81, 9.81, 9.81 / 0.1, 1e3, 1e3};
    for (int k = 0; k < 5; ++k) {
      ASSERT_TRUE(std::isfinite(fast[k]));
      worst = std::max(worst, std::abs(fast[k] - plain[k]) / scale[k]);
    }
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_GT(worst, 0.0);  // the two are different sums, not one code path
}

// The paired evaluation (two wheels, two casters, in the lanes of one register) against the
// scalar one, contact by contact: the same bits, on states that take every branch of the
// friction curves in either lane or both (creep, saturated sliding, the middle of tanh), with
// one, two and three casters (a pair and one left over), ball and sliding.
TEST_F(DriveDynamicsTest, ThePairedEvaluationIsTheScalarOneBitForBit) {
  Rng rng(22, "paired");
  int mixed = 0;
  for (const int casters : {1, 2, 3}) {
    for (const CasterType type : {CasterType::kBall, CasterType::kSliding}) {
      RobotSpec robot = robot_;
      robot.casters.resize(casters, robot_.casters[0]);
      for (int k = 0; k < casters; ++k) robot.casters[k].y() = 0.05 * (k - 1);
      robot.caster_type = type;
      const DriveModel model = MakeDriveModel(robot);
      for (int i = 0; i < 20000; ++i) {
        DriveState state;
        // Speeds from rest (creep, the series) through the middle of tanh to full sliding.
        const double scale = std::pow(10.0, rng.Uniform(-6.0, 0.0));
        const double heading = rng.Uniform(-M_PI, M_PI);
        state.com_velocity = scale * Vec2(std::cos(heading), std::sin(heading));
        state.yaw_rate = rng.Uniform(-3.0, 3.0) * (rng.Uniform() < 0.5 ? scale : 1.0);
        for (double& w : state.wheel_speed) {
          w = rng.Uniform(-15.0, 15.0) * (rng.Uniform() < 0.5 ? scale : 1.0);
        }
        if (rng.Uniform() < 0.1) state = DriveState{};  // at rest: zeros, and their signs
        DriveInputs inputs = inputs_;
        inputs.caster_mu.assign(casters, 0.8);
        inputs.caster_rolling.assign(casters, 0.0);
        inputs.yaw_rad = rng.Uniform(-10.0, 10.0);
        for (int w = 0; w < 2; ++w) {
          inputs.wheel_mu[w] = rng.Uniform(0.03, 1.0);
          inputs.wheel_setpoint[w] = rng.Uniform(-8.0, 8.0) * (rng.Uniform() < 0.3 ? 1e-3 : 1.0);
          inputs.servo_integral_nm[w] = rng.Uniform(-0.5, 0.5) * (rng.Uniform() < 0.3 ? 0.0 : 1.0);
          inputs.wheel_rolling[w] = rng.Uniform(0.0, 0.03);
          inputs.wheel_lateral_m[w] = rng.Uniform(-0.009, 0.009);
          inputs.wheel_slope_cos[w] = std::cos(rng.Uniform(-0.05, 0.05));
        }
        for (int k = 0; k < casters; ++k) {
          inputs.caster_mu[k] = rng.Uniform(0.03, 1.0);
          inputs.caster_rolling[k] = rng.Uniform(0.0, 0.03);
        }
        const std::array<double, 5> paired = DriveAccelerations(model, state, inputs);
        const std::array<double, 5> scalar = DriveAccelerationsScalar(model, state, inputs);
        for (int k = 0; k < 5; ++k) {
          ASSERT_EQ(std::signbit(paired[k]), std::signbit(scalar[k])) << i << " " << k;
          ASSERT_EQ(paired[k], scalar[k])
              << "casters " << casters << " case " << i << " term " << k;
        }
        // How often the two wheels' slip sat on different branches of the curve.
        const DriveForces forces = EvaluateForces(model, state, inputs);
        const double a = std::abs(forces.slip_speed[0]), b = std::abs(forces.slip_speed[1]);
        if (std::min(a, b) < 1e-4 && std::max(a, b) > 1e-2) ++mixed;
      }
    }
  }
  EXPECT_GT(mixed, 1000);  // the lanes' own branches were taken, not only the shared ones
}

TEST_F(DriveDynamicsTest, CentreOfMassOutsideTheSupportIsRejected) {
  RobotSpec robot = robot_;
  robot.center_of_mass = {0.05, 0.0};  // ahead of the axle: the casters would have to pull up
  EXPECT_THROW(MakeDriveModel(robot), std::invalid_argument);
}

TEST_F(DriveDynamicsTest, FrictionIsCappedAtMuNAndOpposesSliding) {
  const Vec2 fast = RegularizedFriction({0.0, 2.0}, 5.0, 0.002);
  EXPECT_NEAR(fast.y(), -5.0, 1e-9);
  EXPECT_DOUBLE_EQ(fast.x(), 0.0);
  // Below the stiction speed it is linear (viscous), with slope mu N / v_s.
  const Vec2 slow = RegularizedFriction({1e-6, 0.0}, 5.0, 0.002);
  EXPECT_NEAR(slow.x(), -5.0 * 1e-6 / 0.002, 1e-6 * 5.0 * 1e-6 / 0.002);
  EXPECT_EQ(RegularizedFriction({0.0, 0.0}, 5.0, 0.002), Vec2(0.0, 0.0));
}

TEST_F(DriveDynamicsTest, AtRestWithNoCommandNothingMovesExactly) {
  DriveState state;
  for (int i = 0; i < 1000; ++i) state = StepDrive(model_, state, inputs_, 0.01);
  EXPECT_EQ(state.com_velocity, Vec2(0.0, 0.0));
  EXPECT_EQ(state.yaw_rate, 0.0);
  EXPECT_EQ(state.wheel_speed[kLeft], 0.0);
}

// The step is implicit: even 50 ms steps against a contact stiffness whose explicit limit is
// under a millisecond settle to the same cruise without oscillating.
TEST_F(DriveDynamicsTest, LargeStepsStayStableAndConverge) {
  inputs_.wheel_setpoint = {6.0, 6.0};
  for (const double dt : {0.0005, 0.005, 0.05}) {
    DriveState state;
    double previous_slip = 0.0;
    int sign_changes = 0;
    for (double t = 0.0; t < 3.0; t += dt) {
      state = StepDrive(model_, state, inputs_, dt);
      const double slip = EvaluateForces(model_, state, inputs_).slip_speed[kLeft];
      ASSERT_TRUE(std::isfinite(slip));
      if (t > 0.5 && slip * previous_slip < 0.0) ++sign_changes;
      previous_slip = slip;
    }
    EXPECT_EQ(sign_changes, 0) << "dt " << dt;
    // Cruise: the wheel turns at what the proportional servo reaches against the casters' drag,
    // and the robot rolls at r * omega less the tyre's creep (under a mm/s).
    EXPECT_NEAR(state.com_velocity.x(), 0.033 * state.wheel_speed[kLeft], 1e-3) << "dt " << dt;
    EXPECT_NEAR(state.wheel_speed[kLeft], 6.0, 0.05) << "dt " << dt;
  }
}

TEST_F(DriveDynamicsTest, OnIceTheWheelsSpinUp) {
  inputs_.wheel_mu = {0.05, 0.05};
  inputs_.caster_mu.assign(robot_.casters.size(), 0.05);
  inputs_.wheel_setpoint = {6.0, 6.0};
  DriveState state;
  for (int i = 0; i < 20; ++i) state = StepDrive(model_, state, inputs_, 0.005);
  // 0.1 s in: the rims move far faster than the chassis, which gains at most mu g per second.
  EXPECT_GT(0.033 * state.wheel_speed[kLeft], 3.0 * state.com_velocity.x());
  EXPECT_LT(state.com_velocity.x(), 0.05 * 9.81 * 0.1 + 1e-6);
}

}  // namespace
}  // namespace odolab::sim

namespace odolab::sim {
namespace {

// The series agrees with std::tanh(x) / x to rounding on its side of 1/8, and meets it there.
TEST(TanhOverXTest, TheSeriesIsTanhOverXToRounding) {
  EXPECT_EQ(TanhOverX(0.0), 1.0);
  double worst = 0.0;
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i * 1e-5;  // to +-0.2, across the switch at 1/8 both ways
    if (x == 0.0) continue;
    const double reference = std::tanh(x) / x;
    worst = std::max(worst, std::abs(TanhOverX(x) - reference) / reference);
  }
  EXPECT_LT(worst, 4.5e-16);  // two units in the last place
  const double below = std::nextafter(0.125, 0.0);
  EXPECT_NEAR(TanhOverX(below), TanhOverX(0.125), 1e-15);
  EXPECT_NEAR(TanhOverX(-below), std::tanh(-below) / -below, 3e-16);
  EXPECT_EQ(TanhOverX(1e300), 1e-300);  // tanh saturates: 1 / x
  EXPECT_EQ(TanhOverX(INFINITY), 0.0);
}

// Past |x| = 22 the friction curves skip the call: tanh(x) is +-1 there to the last bit, so Tanh
// and TanhOverX return std::tanh's own values, bit for bit, both ways across the switch (and
// short of it, where they call it).
TEST(TanhOverXTest, TheSaturatedBranchIsStdTanhBitForBit) {
  for (int i = 0; i <= 400000; ++i) {
    for (const double sign : {1.0, -1.0}) {
      const double x = sign * (18.0 + i * 1e-4);  // 18 to 58, across the switch at 22
      EXPECT_EQ(Tanh(x), std::tanh(x)) << x;
      EXPECT_EQ(TanhOverX(x), std::tanh(x) / x) << x;
      if (::testing::Test::HasFailure()) return;
    }
  }
  for (const double x : {std::nextafter(kTanhIsOne, 0.0), kTanhIsOne, 1e10, 1e300, -1e300}) {
    EXPECT_EQ(Tanh(x), std::tanh(x)) << x;
    EXPECT_EQ(TanhOverX(x), std::tanh(x) / x) << x;
  }
  EXPECT_EQ(Tanh(INFINITY), 1.0);
  EXPECT_EQ(Tanh(-INFINITY), -1.0);
  EXPECT_TRUE(std::isnan(Tanh(NAN)));
  EXPECT_TRUE(std::isnan(TanhOverX(NAN)));
}

// The cached Newton matrix is a speed-up only: from the same state, a step with it agrees with
// one without to the solver's tolerance, through acceleration, cruise, a turn and a stop on ice
// and on tile (each solve is within the tolerance of the same root; a whole run's differences
// would grow on ice, whose weak damping carries them from step to step).
TEST_F(DriveDynamicsTest, NewtonCacheChangesNothingButSpeed) {
  for (const double mu : {0.8, 0.05}) {
    inputs_.wheel_mu = {mu, mu};
    inputs_.caster_mu.assign(robot_.casters.size(), mu);
    DriveState state;
    NewtonCache cache;
    int reused = 0;
    for (int i = 0; i < 1200; ++i) {
      const double t = i * 0.005;
      inputs_.wheel_setpoint =
          t < 2.0 ? std::array<double, 2>{6.0, 6.0}
                  : (t < 4.0 ? std::array<double, 2>{-3.0, 3.0} : std::array<double, 2>{0.0, 0.0});
      const DriveState plain = StepDrive(model_, state, inputs_, 0.005);
      reused += cache.valid && cache.age > 0;
      const DriveState cached = StepDrive(model_, state, inputs_, 0.005, &cache);
      // Twice the tolerance in each velocity's units (the yaw rate's per 0.1 m, a wheel's per
      // its radius): both solves lie within the tolerance of the root.
      constexpr double tol = kDriveToleranceMps;
      ASSERT_NEAR(cached.com_velocity.x(), plain.com_velocity.x(), 2 * tol)
          << "mu " << mu << " step " << i;
      ASSERT_NEAR(cached.com_velocity.y(), plain.com_velocity.y(), 2 * tol);
      ASSERT_NEAR(cached.yaw_rate, plain.yaw_rate, 2 * tol / 0.1);
      ASSERT_NEAR(cached.wheel_speed[kLeft], plain.wheel_speed[kLeft],
                  2 * tol / model_.wheel_radius_m[kLeft]);
      ASSERT_NEAR(cached.wheel_speed[kRight], plain.wheel_speed[kRight],
                  2 * tol / model_.wheel_radius_m[kRight]);
      state = cached;
    }
    // The cache was in use for most steps (else the comparison says nothing).
    EXPECT_GT(reused, 600) << "mu " << mu;
  }
}

}  // namespace
}  // namespace odolab::sim
