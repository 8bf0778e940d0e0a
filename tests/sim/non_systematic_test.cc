// Tests for the non-systematic error sources (sim/value_noise.h, sim/floor_profile.h, the tyres'
// contact wander, the servos' noise, the encoders' phase) and the tyre model's closed forms
// (sim/drive_dynamics.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "sim/drive_dynamics.h"
#include "sim/encoder_sensor.h"
#include "sim/floor_profile.h"
#include "sim/geometry.h"
#include "sim/rng.h"
#include "sim/simulator.h"
#include "sim/value_noise.h"
#include "tests/physics_limits.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

struct Moments {
  double mean = 0.0;
  double stddev = 0.0;
};

template <typename F>
Moments Sample(int n, const F& f) {
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double v = f(i);
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(sum_sq / n - mean * mean)};
}

TEST(ValueNoiseTest, UnitVarianceAtEveryPointNotOnlyAtTheNodes) {
  constexpr int kSeeds = 20000;
  for (const double t : {0.0, 0.25, 0.5, 0.9}) {
    const Moments one = Sample(kSeeds, [&](int s) { return ValueNoise1(s, 3.0 + t); });
    const Moments two = Sample(kSeeds, [&](int s) { return ValueNoise2(s, -2.0 + t, 5.0 + t); });
    EXPECT_NEAR(one.mean, 0.0, 5.0 / std::sqrt(kSeeds)) << t;
    EXPECT_NEAR(one.stddev, 1.0, 5.0 / std::sqrt(2.0 * kSeeds)) << t;
    EXPECT_NEAR(two.mean, 0.0, 5.0 / std::sqrt(kSeeds)) << t;
    EXPECT_NEAR(two.stddev, 1.0, 5.0 / std::sqrt(2.0 * kSeeds)) << t;
  }
  // At a node it is the node's value; it is continuous across a node.
  EXPECT_DOUBLE_EQ(ValueNoise1(7, 4.0), LatticeValue(7, 4, 0));
  EXPECT_NEAR(ValueNoise1(7, 4.0 - 1e-9), ValueNoise1(7, 4.0 + 1e-9), 1e-6);
}

// Two points side by side give each point's own noise, bit for bit, with each lane's square
// kept as the scalar call keeps it: two points wandering slowly (a wheel's contact), across
// nodes and negative coordinates, and jumping between far squares.
TEST(ValueNoiseTest, ThePairsAreEachPointsOwnBitForBit) {
  Rng rng(41, "noise_pairs");
  LatticeSquare pair_squares[2], scalar_squares[2], pair_1d[2], scalar_1d[2];
  const std::array<std::uint64_t, 2> seeds = {0x1234, 0x9876};
  double p[2][2] = {{-3.0, 2.0}, {0.5, -0.5}};
  int reused = 0;
  for (int i = 0; i < 200000; ++i) {
    for (auto& point : p) {
      for (double& c : point) {
        c = i % 97 == 0   ? rng.Uniform(-1e3, 1e3)
            : i % 89 == 0 ? std::round(c)  // on a node
                          : c + rng.Uniform(-0.02, 0.02);
      }
    }
    const LatticeSquare before = pair_squares[0];
    const Pair two = ValueNoise2Pair(seeds[0], Pair{p[0][0], p[1][0]}, Pair{p[0][1], p[1][1]},
                                     pair_squares[0], pair_squares[1]);
    reused += before.valid && before.i == pair_squares[0].i && before.j == pair_squares[0].j;
    const Pair one = ValueNoise1Pair(seeds, Pair{p[0][0], p[1][1]}, pair_1d[0], pair_1d[1]);
    for (int lane = 0; lane < 2; ++lane) {
      const double want2 = ValueNoise2(seeds[0], p[lane][0], p[lane][1], scalar_squares[lane]);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(two[lane]), std::bit_cast<std::uint64_t>(want2))
          << i << " lane " << lane;
      ASSERT_EQ(two[lane], ValueNoise2(seeds[0], p[lane][0], p[lane][1])) << i;
      const double want1 = ValueNoise1(seeds[lane], lane == 0 ? p[0][0] : p[1][1], scalar_1d[lane]);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(one[lane]), std::bit_cast<std::uint64_t>(want1))
          << i << " lane " << lane;
    }
  }
  EXPECT_GT(reused, 150000);  // mostly from the kept square, as a wheel's contact is
}

// The tyre model's linear regime is F = -N (C_x kappa, C_y tan alpha): the same slip ratio gives
// the same force at any speed, and the regularisation speed v_s changes it only by the relative
// (v_s / speed)^2 / 2 of the slip ratio's denominator; the force never exceeds mu N.
TEST(TyreForceTest, ASlipRatioNotASlipSpeedAndCappedAtMuN) {
  const double n = 5.0, mu = 0.8, cx = 10.0, cy = 8.0;
  for (const double speed : {0.05, 0.2, 0.5}) {
    for (const double v_s : {0.0005, 0.002, 0.008}) {
      const double kappa = 1e-3;  // rim faster than the ground by 0.1 % of the mean speed
      const double ground = speed * (1.0 - 0.5 * kappa);
      const double rim = speed * (1.0 + 0.5 * kappa);
      const double regularisation = 0.5 * (v_s / speed) * (v_s / speed);
      const double tolerance = 1e-3 + regularisation;  // and the tanh's curvature
      const Vec2 f = TyreForce({ground, 0.0}, rim, n, mu, cx, cy, v_s);
      EXPECT_NEAR(f.x(), n * cx * kappa, tolerance * n * cx * kappa) << speed << " " << v_s;
      EXPECT_EQ(f.y(), 0.0);
      const Vec2 side = TyreForce({speed, -0.001 * speed}, speed, n, mu, cx, cy, v_s);
      EXPECT_NEAR(side.y(), n * cy * 0.001, tolerance * n * cy * 0.001) << speed << " " << v_s;
    }
  }
  const Vec2 spin = TyreForce({0.0, 0.0}, 1.0, n, mu, cx, cy, 0.002);
  EXPECT_NEAR(spin.norm(), mu * n, 1e-9);
  EXPECT_GT(spin.x(), 0.0);  // a spinning wheel pushes the robot forward
  EXPECT_EQ(TyreForce({0.0, 0.0}, 0.0, n, mu, cx, cy, 0.002), Vec2(0.0, 0.0));
}

TEST(EncoderPhaseTest, EachRunStartsSomewhereWithinATick) {
  EncoderSpec spec;
  const std::array<double, 2> a = EncoderPhase(spec, 1);
  const std::array<double, 2> b = EncoderPhase(spec, 2);
  EXPECT_NE(a, b);
  EXPECT_NE(a[0], a[1]);
  for (const double p : {a[0], a[1], b[0], b[1]}) {
    EXPECT_GE(p, 0.0);
    EXPECT_LT(p, 1.0);
  }
  const Moments m = Sample(20000, [&](int s) { return EncoderPhase(spec, s)[0]; });
  EXPECT_NEAR(m.mean, 0.5, 0.01);
  EXPECT_NEAR(m.stddev, std::sqrt(1.0 / 12.0), 0.01);
  spec.random_phase = false;
  EXPECT_EQ(EncoderPhase(spec, 1), (std::array<double, 2>{0.0, 0.0}));
  // A wheel 0.75 of a tick past a boundary counts its first tick after a quarter of one.
  const double tick = 2.0 * std::numbers::pi / 4096.0;
  EXPECT_EQ(EncoderTicks(0.2 * tick, 0, 4096, 0.75), 0);
  EXPECT_EQ(EncoderTicks(0.3 * tick, 0, 4096, 0.75), 1);
}

WorldSpec FlatHall() {
  WorldSpec world = LoadWorldSpec(odolab::testing::ShippedWorld("calibration_hall"));
  world.surfaces.clear();
  RobotSpec unused;
  odolab::testing::Systematic(world, unused);
  return world;
}

RobotSpec SystematicWafflePi() {
  RobotSpec robot = LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi"));
  WorldSpec unused;
  odolab::testing::Systematic(unused, robot);
  return robot;
}

SimOptions NoLidar() {
  SimOptions options;
  options.lidar_enabled = false;
  return options;
}

struct Straight {
  double encoder_m[2] = {0.0, 0.0};  // each wheel's ticks as distance (effective radius)
  double true_m = 0.0;
  double yaw_rad = 0.0;
};

// Drives 2 m straight across x = -4 from the hall's spawn (-5, 0) and stops.
Straight DriveAcross(const WorldSpec& world, const RobotSpec& robot, std::uint64_t seed = 1) {
  Simulator sim(world, robot, NoLidar(), seed);
  const base::Pose2 start = sim.pose();
  while (sim.time_s() < 12.0) sim.Step(sim.time_s() < 10.0 ? base::Twist{0.2, 0.0} : base::Twist{});
  Straight s;
  const base::EncoderSample ticks = sim.encoders();
  for (int w = 0; w < 2; ++w) {
    s.encoder_m[w] = (w == 0 ? ticks.left_ticks : ticks.right_ticks) * 2.0 * std::numbers::pi *
                     sim.model().drive.wheel_radius_m[w] / robot.encoder.ticks_per_rev;
  }
  s.true_m = std::hypot(sim.pose().x_m - start.x_m, sim.pose().y_m - start.y_m);
  s.yaw_rad = sim.pose().yaw_rad - start.yaw_rad;
  return s;
}

// The arc length of the raised-cosine envelope of a bump of height h and contact width w under
// a wheel of radius r, less its horizontal extent: what the wheel rolls in excess.
double BumpExcess(double h, double w, double r) {
  const double width = w + 2.0 * std::sqrt(2.0 * r * h);
  double excess = 0.0;
  constexpr int kSteps = 100000;
  for (int i = 0; i < kSteps; ++i) {
    const double u = (i + 0.5) / kSteps * width - 0.5 * width;
    const double slope =
        -0.5 * h * std::sin(2.0 * std::numbers::pi * u / width) * 2.0 * std::numbers::pi / width;
    excess += (std::sqrt(1.0 + slope * slope) - 1.0) * width / kSteps;
  }
  return excess;
}

// Rolling over a bump, each wheel turns by the bump's excess arc length more than it moves: the
// encoders over-count by it (Borenstein & Feng's "travel over uneven floors").
TEST(FloorProfileTest, ABumpUnderBothWheelsAddsItsArcLengthToTheEncoders) {
  const RobotSpec robot = SystematicWafflePi();
  const WorldSpec flat = FlatHall();
  WorldSpec bumpy = flat;
  bumpy.relief.bumps.push_back({{-4.0, -1.0}, {-4.0, 1.0}, 0.01, 0.05, "cable", 0});
  const Straight before = DriveAcross(flat, robot);
  const Straight after = DriveAcross(bumpy, robot);
  const double excess = BumpExcess(0.01, 0.05, 0.033);
  EXPECT_NEAR(excess, 2.4e-3, 0.2e-3);  // pi^2 h^2 / (4 w), about
  for (int w = 0; w < 2; ++w) {
    const double over = (after.encoder_m[w] - after.true_m) - (before.encoder_m[w] - before.true_m);
    EXPECT_NEAR(over, excess, 0.15 * excess) << "wheel " << w;
  }
  EXPECT_NEAR(after.yaw_rad, before.yaw_rad, 1e-3);  // both wheels alike: no turn
}

// A bump under the left wheel alone slows it: the robot turns left by about the excess over the
// track, while its encoders (equal) say it went straight: a non-systematic heading error.
TEST(FloorProfileTest, ABumpUnderOneWheelTurnsTheRobotUnseen) {
  const RobotSpec robot = SystematicWafflePi();
  WorldSpec bumpy = FlatHall();
  bumpy.relief.bumps.push_back({{-4.0, 0.10}, {-4.0, 0.25}, 0.01, 0.05, "cable", 0});
  const Straight s = DriveAcross(bumpy, robot);
  const double predicted = BumpExcess(0.01, 0.05, 0.033) / robot.wheel_separation;
  EXPECT_GT(s.yaw_rad, 0.5 * predicted);
  EXPECT_LT(s.yaw_rad, 1.5 * predicted);
  EXPECT_NEAR(s.encoder_m[0], s.encoder_m[1], 2e-4);
}

// A bump's height is the raised cosine of the distance to its segment, out to half its width
// (the envelope's), everywhere around it: beside it, past its ends, at its corners' diagonals,
// just inside and just outside the edge.
TEST(FloorProfileTest, ABumpsProfileIsTheCosineOfTheDistanceToItsSegment) {
  WorldSpec world = FlatHall();
  const Vec2 a(-1.0, 0.5), b(1.5, -0.7);
  const double h = 0.012, w = 0.06, r = 0.033;
  world.relief.bumps.push_back({a, b, h, w, "cable protector", 0});
  const FloorProfile floor(world, r, 1);
  const double width = w + 2.0 * std::sqrt(2.0 * r * h);
  Rng rng(5, "bump");
  int on = 0, off = 0;
  for (int i = 0; i < 20000; ++i) {
    // A point at a chosen distance from a chosen point of the segment (ends included), in a random
    // direction: distances straddle half the width.
    const double f = std::clamp(rng.Uniform(-0.1, 1.1), 0.0, 1.0);
    const double heading = rng.Uniform(-M_PI, M_PI);
    const double d = rng.Uniform(0.0, 0.6) * width;
    const Vec2 p = a + f * (b - a) + d * Vec2(std::cos(heading), std::sin(heading));
    const double u = std::sqrt(PointSegmentDistanceSquared(p, a, b));
    const double expected =
        u < 0.5 * width ? 0.5 * h * (1.0 + std::cos(2.0 * std::numbers::pi * u / width)) : 0.0;
    ASSERT_NEAR(floor.Height(p, false), expected, 1e-12) << "at (" << p.x() << ", " << p.y() << ")";
    (u < 0.5 * width ? on : off) += 1;
  }
  EXPECT_GT(on, 5000);
  EXPECT_GT(off, 1000);
}

TEST(FloorProfileTest, JointsAreBridgedAndRoughnessHasItsSpread) {
  WorldSpec world = FlatHall();
  world.relief.joint_spacing_m = 0.3;
  world.relief.joint_width_m = 0.004;
  world.relief.joint_depth_m = 0.001;
  const FloorProfile joints(world, 0.033, 1);
  // A 4 mm groove under a 33 mm wheel: the sagitta, 0.06 mm, not the 1 mm depth.
  EXPECT_NEAR(joints.Height({0.3, 0.15}, true), -0.004 * 0.004 / (8 * 0.033), 1e-12);
  EXPECT_EQ(joints.Height({0.3, 0.15}, false), 0.0);  // a zone without joints
  EXPECT_EQ(joints.Height({0.15, 0.15}, true), 0.0);
  world.relief = {};
  world.relief.roughness_stddev_m = 0.0005;
  world.relief.roughness_scale_m = 0.2;
  const Moments m = Sample(20000, [&](int s) {
    return FloorProfile(world, 0.033, s).Height({0.05 * s, 0.0}, true);
  });
  EXPECT_NEAR(m.stddev, 0.0005, 0.00003);
  // The slope is the height's derivative.
  const FloorProfile rough(world, 0.033, 3);
  const Vec2 p(0.37, -0.21), d(0.6, 0.8);
  const double numeric =
      (rough.Height(p + 1e-6 * d, true) - rough.Height(p - 1e-6 * d, true)) / 2e-6;
  EXPECT_NEAR(rough.Slope(p, d, true), numeric, 1e-6);
}

TEST(ContactWanderTest, BoundedWithItsStatedSpreadAndOffWhenZero) {
  RobotSpec robot = SystematicWafflePi();
  robot.tyre.contact_wander = 0.001;
  robot.tyre.contact_wander_length = 0.2;
  Simulator sim(FlatHall(), robot, NoLidar(), 4);
  double sum_sq = 0.0;
  int n = 0;
  while (sim.time_s() < 50.0) {  // 10 m: 50 correlation lengths
    sim.Step({0.2, 0.0});
    for (const double o : sim.contact_offset_m()) {
      EXPECT_LE(std::abs(o), 0.5 * robot.wheel_width);
      sum_sq += o * o;
      ++n;
    }
  }
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_GT(rms, 0.6e-3);
  EXPECT_LT(rms, 1.4e-3);
  robot.tyre.contact_wander = 0.0;
  Simulator off(FlatHall(), robot, NoLidar(), 4);
  for (int i = 0; i < 100; ++i) off.Step({0.2, 0.0});
  EXPECT_EQ(off.contact_offset_m(), (std::array<double, 2>{0.0, 0.0}));
}

// The servos' noise makes two seeds' runs differ; off, the seed no longer matters.
TEST(ServoNoiseTest, RunsDifferBySeedOnlyWithNoise) {
  RobotSpec robot = SystematicWafflePi();
  robot.motor.speed_noise = 0.004;
  const Straight a = DriveAcross(FlatHall(), robot, 1);
  const Straight b = DriveAcross(FlatHall(), robot, 2);
  EXPECT_NE(a.yaw_rad, b.yaw_rad);
  EXPECT_NE(a.true_m, b.true_m);
  EXPECT_NEAR(a.true_m, b.true_m, 0.01);  // a fraction of a percent of the 2 m
  robot.motor.speed_noise = 0.0;
  EXPECT_EQ(DriveAcross(FlatHall(), robot, 1).true_m, DriveAcross(FlatHall(), robot, 2).true_m);
}

// At rest the servos' noise (relative to the commanded speed) moves nothing.
TEST(ServoNoiseTest, AtRestNothingMoves) {
  const RobotSpec robot = LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi"));
  Simulator sim(LoadWorldSpec(odolab::testing::ShippedWorld("calibration_hall")), robot, NoLidar(),
                1);
  const base::Pose2 start = sim.pose();
  while (sim.time_s() < 10.0) sim.Step({});
  EXPECT_EQ(sim.pose().x_m, start.x_m);
  EXPECT_EQ(sim.pose().yaw_rad, start.yaw_rad);
}

}  // namespace
}  // namespace odolab::sim
