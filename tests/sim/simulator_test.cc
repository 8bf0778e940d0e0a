// Tests for sim/simulator.h: the TurtleBot3's physics against closed-form kinematics and the
// lab's expected tick counts.
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mapper/base/input_error.h"
#include "sim/geometry.h"
#include "sim/lidar_sensor.h"
#include "sim/truth_sensor.h"
#include "sim/world_spec.h"
#include "tests/physics_limits.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// The closed-form kinematics, written here apart from mapper/odometry.h: the pose after the
// wheels roll ds_left and ds_right along an arc (a straight line when they are equal).
base::Pose2 ArcStep(const base::Pose2& pose, double ds_left, double ds_right, double separation) {
  const double ds = 0.5 * (ds_left + ds_right);
  const double dtheta = (ds_right - ds_left) / separation;
  if (std::abs(dtheta) < 1e-12) {
    return {pose.x_m + ds * std::cos(pose.yaw_rad), pose.y_m + ds * std::sin(pose.yaw_rad),
            pose.yaw_rad};
  }
  const double radius = ds / dtheta;
  return {pose.x_m + radius * (std::sin(pose.yaw_rad + dtheta) - std::sin(pose.yaw_rad)),
          pose.y_m - radius * (std::cos(pose.yaw_rad + dtheta) - std::cos(pose.yaw_rad)),
          base::WrapAngle(pose.yaw_rad + dtheta)};
}

// Ticks from 'from' to 'to' of an int32 counter that may have wrapped around once.
std::int64_t TickDelta(std::int32_t from, std::int32_t to) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(to) -
                                   static_cast<std::uint32_t>(from));
}

using base::Pose2;

// The calibration hall with one uniform floor of friction 'mu' and no relief.
WorldSpec HallWithMu(double mu) {
  WorldSpec world = LoadWorldSpec(odolab::testing::ShippedWorld("calibration_hall"));
  world.floor_mu = mu;
  world.surfaces.clear();
  world.relief = {};
  return world;
}

RobotSpec WafflePi() { return LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi")); }

// The robot with every non-systematic error source off (tests/physics_limits.h).
RobotSpec Systematic(RobotSpec robot) {
  WorldSpec unused;
  odolab::testing::Systematic(unused, robot);
  return robot;
}

// The no-slip limit's robot: casters that roll freely, rigid tyres.
RobotSpec FreeCasters(RobotSpec robot) {
  WorldSpec unused;
  odolab::testing::NoSlipLimit(unused, robot);
  return robot;
}

// The hall with no rolling resistance of its own.
WorldSpec SmoothHall(double mu) {
  WorldSpec world = HallWithMu(mu);
  world.floor_rolling_resistance = 0.0;
  return world;
}

SimOptions NoLidar(double dt = 0.005) {
  SimOptions options;
  options.dt_s = dt;
  options.lidar_enabled = false;
  options.imu_enabled = false;  // its 200 Hz would forbid the 10 ms steps
  return options;
}

// Runs 'command(t)' for 'duration_s', then 2 s of standstill; integrates the ideal (no-slip,
// exact-arc) kinematics of the true wheel angles alongside, step by step.
struct DriveRun {
  Pose2 start;
  Pose2 end;
  Pose2 ideal;  // where the wheel angles say the robot is
  std::int64_t left_ticks = 0;
  std::int64_t right_ticks = 0;
  std::vector<Pose2> path;  // truth at the encoder samples
};

DriveRun Drive(Simulator& sim, double duration_s,
               const std::function<base::Twist(double)>& command) {
  DriveRun run;
  run.start = sim.pose();
  run.ideal = run.start;
  const base::EncoderSample first = sim.encoders();
  double left0 = sim.wheel_angle_rad(kLeft);
  double right0 = sim.wheel_angle_rad(kRight);
  const RobotSpec& robot = sim.robot();
  const DriveModel& drive = sim.model().drive;  // the wheels' effective rolling radii
  const double total = duration_s + 2.0;
  while (sim.time_s() < total - 1e-9) {
    const double t = sim.time_s();
    const StepEvents& events = sim.Step(t < duration_s ? command(t) : base::Twist{});
    const double left = sim.wheel_angle_rad(kLeft);
    const double right = sim.wheel_angle_rad(kRight);
    run.ideal = ArcStep(run.ideal, drive.wheel_radius_m[kLeft] * (left - left0),
                        drive.wheel_radius_m[kRight] * (right - right0), robot.wheel_separation);
    left0 = left;
    right0 = right;
    if (const auto* truth = events.Get<TruthSample>()) run.path.push_back(truth->pose);
  }
  run.end = sim.pose();
  const base::EncoderSample last = sim.encoders();
  run.left_ticks = TickDelta(first.left_ticks, last.left_ticks);
  run.right_ticks = TickDelta(first.right_ticks, last.right_ticks);
  return run;
}

double Distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// A gentle straight run: the servos' acceleration limit at a tenth of the preset's.
RobotSpec Gentle(RobotSpec robot) {
  robot.motor.max_acceleration /= 10.0;
  return robot;
}

TEST(SimulatorTest, NoSlipLimitMatchesTheWheelKinematicsWithinAMillimetre) {
  Simulator sim(SmoothHall(2.0), FreeCasters(Gentle(WafflePi())), NoLidar(), 1);
  const DriveRun run = Drive(sim, 5.0, [](double) { return base::Twist{0.2, 0.0}; });
  EXPECT_NEAR(Distance(run.start, run.end), 1.0, 0.02);  // about 1 m
  EXPECT_LT(Distance(run.end, run.ideal), 1e-3);
  EXPECT_LT(std::abs(base::WrapAngle(run.end.yaw_rad - run.ideal.yaw_rad)), 1e-4);
}

TEST(SimulatorTest, SteadyCruiseHasAlmostNoSlip) {
  Simulator sim(HallWithMu(0.8), WafflePi(), NoLidar(), 1);
  for (int i = 0; i < 600; ++i) sim.Step({0.2, 0.0});  // 3 s
  const DriveForces forces = EvaluateForces(MakeDriveModel(sim.robot()), sim.drive_state(), [&] {
    DriveInputs in;
    in.wheel_mu = {0.8, 0.8};
    in.caster_mu = {0.8, 0.8};
    in.caster_rolling = {0.0, 0.0};
    return in;
  }());
  // Creep against the casters' drag only: well under a millimetre per second.
  EXPECT_LT(std::abs(forces.slip_speed[kLeft]), 1e-3);
  EXPECT_NEAR(sim.drive_state().com_velocity.norm(), 0.2, 1e-3);
}

// The lab's expected ticks: 4096 x / (2 pi r) per wheel for a straight run of x metres. In the
// no-slip limit (casters that roll freely, a rigid tyre) the counts match them to 1e-4.
TEST(SimulatorTest, TenMetresStraightGiveTheLabsTickCount) {
  RobotSpec robot = FreeCasters(Gentle(WafflePi()));
  Simulator sim(SmoothHall(2.0), robot, NoLidar(), 1);
  const DriveRun run = Drive(sim, 50.0, [](double) { return base::Twist{0.2, 0.0}; });
  const double x_true = Distance(run.start, run.end);
  EXPECT_NEAR(x_true, 10.0, 0.1);
  const double expected = 4096.0 * x_true / (2.0 * M_PI * 0.033);
  EXPECT_NEAR(197545.0 * x_true / 10.0, expected, 1.0);  // the lab's number, to the tick
  EXPECT_NEAR(run.left_ticks, expected, 1e-4 * expected);
  EXPECT_NEAR(run.right_ticks, expected, 1e-4 * expected);
}

// With the preset's ball casters the tyres creep to pull them: the encoders run ahead of the
// truth by the tyre model's closed-form slip ratio kappa = (mu / C_x) atanh(F / mu N), F each
// wheel's half of the casters' rolling resistance (rim speed / ground speed = (1 + kappa / 2) /
// (1 - kappa / 2) with the mean speed as kappa's denominator), the same at any friction and
// speed, and count for the EFFECTIVE rolling radius r - (N / k_radial) / 3.
TEST(SimulatorTest, CasterDragMakesTheTyresCreepByTheClosedFormAmount) {
  for (const double mu : {0.8, 2.0}) {
    for (const double speed : {0.1, 0.2}) {
      const RobotSpec robot = Systematic(Gentle(WafflePi()));
      Simulator sim(SmoothHall(mu), robot, NoLidar(), 1);
      const DriveRun run = Drive(sim, 10.0 / speed, [&](double) {
        return base::Twist{speed, 0.0};
      });
      const double x_true = Distance(run.start, run.end);
      const DriveModel model = MakeDriveModel(robot);
      const double drag_per_wheel =
          0.5 * robot.caster_rolling_resistance * model.caster_normal_n * 2.0;
      const double kappa = mu / robot.tyre.longitudinal_stiffness *
                           std::atanh(drag_per_wheel / (mu * model.wheel_normal_n[kLeft]));
      const double r_e = 0.033 - model.wheel_normal_n[kLeft] / robot.tyre.radial_stiffness / 3.0;
      EXPECT_DOUBLE_EQ(model.wheel_radius_m[kLeft], r_e);
      const double expected =
          4096.0 * x_true / (2.0 * M_PI * r_e) * (1.0 + 0.5 * kappa) / (1.0 - 0.5 * kappa);
      EXPECT_GT(kappa, 5e-4);  // large enough to be seen against the 1e-5 tick quantisation
      EXPECT_NEAR(run.left_ticks, expected, 5e-5 * expected) << mu << " " << speed;
      EXPECT_NEAR(run.right_ticks, expected, 5e-5 * expected) << mu << " " << speed;
    }
  }
}

// Ten in-place turns: each wheel rolls 10 pi s for a wheel separation s, which is
// 4096 * 10 pi s / (2 pi r) = 20480 s / r ticks (178,114 for s = 0.287 m, r = 0.033 m; the right
// wheel forward, the left backward), in the no-slip limit.
TEST(SimulatorTest, TenTurnsInPlaceGiveTheLabsTickCount) {
  RobotSpec robot = FreeCasters(Gentle(WafflePi()));  // the no-slip limit
  Simulator sim(SmoothHall(2.0), robot, NoLidar(), 1);
  // 1 rad/s for 20 pi seconds is ten turns (the ramps are symmetric).
  double yaw_turned = 0.0;
  double last_yaw = sim.pose().yaw_rad;
  const double duration = 20.0 * M_PI;
  while (sim.time_s() < duration + 3.0) {
    sim.Step(sim.time_s() < duration ? base::Twist{0.0, 1.0} : base::Twist{});
    yaw_turned += base::WrapAngle(sim.pose().yaw_rad - last_yaw);
    last_yaw = sim.pose().yaw_rad;
  }
  const double turns = yaw_turned / (2.0 * M_PI);
  EXPECT_NEAR(turns, 10.0, 0.05);
  EXPECT_NEAR(20480.0 * 0.287 / 0.033, 178114.0, 1.0);  // the lab's number, to the tick
  const double expected = 20480.0 * 0.287 / 0.033 * turns / 10.0;
  const base::EncoderSample ticks = sim.encoders();
  EXPECT_NEAR(ticks.right_ticks, expected, 2e-3 * expected);
  EXPECT_NEAR(-ticks.left_ticks, expected, 2e-3 * expected);
}

TEST(SimulatorTest, UnequalWheelsDriveThePredictedArc) {
  RobotSpec robot = Systematic(Gentle(WafflePi()));
  robot.wheel_radius_left = 0.0325;
  robot.wheel_radius_right = 0.0335;
  Simulator sim(HallWithMu(2.0), robot, NoLidar(), 1);
  // Equal commands: the wheels turn equally, the right one covers 0.0335 / 0.0325 as much.
  const DriveRun run = Drive(sim, 30.0, [](double) { return base::Twist{0.2, 0.0}; });
  const double predicted = 0.5 * robot.wheel_separation * (0.0335 + 0.0325) / (0.0335 - 0.0325);
  EXPECT_NEAR(predicted, 9.471, 1e-3);
  // The circle through three points of the path (start, middle, end).
  const Pose2& a = run.path.front();
  const Pose2& b = run.path[run.path.size() / 2];
  const Pose2& c = run.path.back();
  const double ab = Distance(a, b), bc = Distance(b, c), ca = Distance(c, a);
  const double area =
      0.5 * std::abs((b.x_m - a.x_m) * (c.y_m - a.y_m) - (c.x_m - a.x_m) * (b.y_m - a.y_m));
  const double radius = ab * bc * ca / (4.0 * area);
  EXPECT_NEAR(radius, predicted, 0.02 * predicted);
  EXPECT_GT(run.end.yaw_rad, 0.3);  // it curved left (the right wheel is bigger)
}

TEST(SimulatorTest, HardAccelerationOnIceMakesTheEncodersOverCount) {
  Simulator sim(HallWithMu(0.05), WafflePi(), NoLidar(), 1);
  const DriveRun run = Drive(sim, 3.0, [](double) { return base::Twist{0.26, 0.0}; });
  const double encoder_distance =
      0.5 * (run.left_ticks + run.right_ticks) * 2.0 * M_PI * 0.033 / 4096.0;
  const double true_distance = Distance(run.start, run.end);
  EXPECT_GT(encoder_distance, true_distance * 1.02) << encoder_distance << " vs " << true_distance;
}

TEST(SimulatorTest, InPlaceTurnsWithCasterDragOverCount) {
  Simulator sim(HallWithMu(0.8), WafflePi(), NoLidar(), 1);
  double yaw_turned = 0.0;
  double last_yaw = sim.pose().yaw_rad;
  while (sim.time_s() < 4.0 * M_PI + 2.0) {
    sim.Step(sim.time_s() < 4.0 * M_PI ? base::Twist{0.0, 1.0} : base::Twist{});
    yaw_turned += base::WrapAngle(sim.pose().yaw_rad - last_yaw);
    last_yaw = sim.pose().yaw_rad;
  }
  // The ticks the true turn would take without slip, and the ones counted.
  const double no_slip = yaw_turned * 0.5 * 0.287 / 0.033 * 4096.0 / (2.0 * M_PI);
  const base::EncoderSample ticks = sim.encoders();
  EXPECT_GT(ticks.right_ticks, no_slip * 1.001);
  EXPECT_GT(-ticks.left_ticks, no_slip * 1.001);
}

TEST(SimulatorTest, AtRestForAMinuteItDoesNotDrift) {
  Simulator sim(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world")), WafflePi(),
                NoLidar(), 1);
  const Pose2 start = sim.pose();
  while (sim.time_s() < 60.0) sim.Step({});
  EXPECT_LT(Distance(start, sim.pose()), 1e-6);
  EXPECT_LT(std::abs(sim.pose().yaw_rad - start.yaw_rad), 1e-6);
  EXPECT_EQ(sim.encoders().left_ticks, 0);
}

TEST(SimulatorTest, DrivingIntoAWallNeitherTunnelsNorBreaks) {
  // turtlebot3_world's flat wall face at y = 2.54; drive at it at full speed from y = 1.6.
  Simulator sim(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world")), WafflePi(),
                NoLidar(), 1, Pose2{0.55, 1.6, M_PI / 2});
  double max_y = -1e9;
  while (sim.time_s() < 10.0) {
    sim.Step({0.26, 0.0});
    const Pose2 p = sim.pose();
    ASSERT_TRUE(std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad));
    max_y = std::max(max_y, p.y_m);
  }
  // The footprint's front is 0.077 m ahead of base_link: it stops at the wall, with Box2D's skin.
  EXPECT_LT(max_y, 2.54 - 0.077 + 0.02);
  EXPECT_GT(max_y, 2.54 - 0.077 - 0.02);
  EXPECT_GT(sim.contact_steps(), 100);
  // The wheels kept turning against the wall: the encoders ran on past the true travel.
  EXPECT_GT(sim.encoders().left_ticks * 2.0 * M_PI * 0.033 / 4096.0, 2.0);
}

// The contact solve is implicit: the same manoeuvre at 1, 2, 5 and 10 ms steps lands in the same
// place (to a millimetre over 2 m of driving and a turn). The noise sources are off: a servo
// noise path drawn at another step is another path.
TEST(SimulatorTest, ResultsConvergeAcrossStepSizes) {
  std::vector<Pose2> ends;
  for (const double dt : {0.001, 0.002, 0.005, 0.01}) {
    Simulator sim(HallWithMu(0.8), Systematic(WafflePi()), NoLidar(dt), 1);
    const DriveRun run = Drive(sim, 12.0, [](double t) {
      return t < 5.0 ? base::Twist{0.2, 0.0}
                     : (t < 8.0 ? base::Twist{0.0, 0.8} : base::Twist{0.2, 0.3});
    });
    ends.push_back(run.end);
  }
  for (std::size_t k = 1; k < ends.size(); ++k) {
    EXPECT_LT(Distance(ends[k], ends[0]), 2e-3) << k;
    EXPECT_LT(std::abs(base::WrapAngle(ends[k].yaw_rad - ends[0].yaw_rad)), 2e-3) << k;
  }
}

TEST(SimulatorTest, EncoderCountersWrapAroundLikeInt32) {
  SimOptions options = NoLidar();
  options.initial_left_ticks = 2147483647 - 1000;
  options.initial_right_ticks = -2147483647 + 1000;
  Simulator sim(HallWithMu(0.8), WafflePi(), options, 1);
  base::EncoderSample first = sim.encoders();
  std::int64_t left = 0;
  std::int64_t right = 0;
  while (sim.time_s() < 3.0) {
    const StepEvents& events = sim.Step({0.2, -0.5});
    if (const auto* encoder = events.Get<base::EncoderSample>()) {
      left += TickDelta(first.left_ticks, encoder->left_ticks);
      right += TickDelta(first.right_ticks, encoder->right_ticks);
      first = *encoder;
    }
  }
  left += TickDelta(first.left_ticks, sim.encoders().left_ticks);
  right += TickDelta(first.right_ticks, sim.encoders().right_ticks);
  EXPECT_LT(sim.encoders().left_ticks, 0) << "the left counter wrapped past INT32_MAX";
  const double turned = 4096.0 / (2.0 * M_PI);
  EXPECT_NEAR(left, sim.wheel_angle_rad(kLeft) * turned, 1.5);
  EXPECT_NEAR(right, sim.wheel_angle_rad(kRight) * turned, 1.5);
}

TEST(SimulatorTest, EncodersAndTruthAreSampledAt30Hz) {
  Simulator sim(HallWithMu(0.8), WafflePi(), NoLidar(), 1);
  std::vector<double> stamps;
  while (sim.time_s() < 1.0) {
    const StepEvents& events = sim.Step({0.1, 0.0});
    if (const auto* encoder = events.Get<base::EncoderSample>()) {
      const auto* truth = events.Get<TruthSample>();
      ASSERT_NE(truth, nullptr);
      EXPECT_EQ(truth->stamp_s, encoder->stamp_s);
      stamps.push_back(encoder->stamp_s);
    }
  }
  ASSERT_EQ(stamps.size(), 30u);
  for (std::size_t k = 0; k < stamps.size(); ++k) EXPECT_NEAR(stamps[k], k / 30.0, 1e-12);
}

// The chassis is a Box2D body, but the LiDAR never sees it: in a room every beam reads the
// range an independent cast of the walls alone gives (the sensor sits inside the footprint, so
// a body the rays could hit would end every beam within 0.2 m).
TEST(SimulatorTest, TheLidarIgnoresTheRobotsOwnBody) {
  const WorldSpec room = ParseWorldSpec(R"(name: room
bounds: [-2, -2, 2, 2]
obstacles:
  - {type: box, center: [0, 1.5], size: [3, 0.1]}
  - {type: box, center: [0, -1.5], size: [3, 0.1]}
  - {type: box, center: [1.5, 0], size: [0.1, 3]}
  - {type: box, center: [-1.5, 0], size: [0.1, 3]}
)",
                                        "room.yaml", ".");
  RobotSpec robot = WafflePi();
  robot.lidar.noise = RangeNoise::kNone;
  Simulator sim(room, robot, SimOptions{}, 1, Pose2{0.1, -0.2, 0.4});
  const base::LaserScan* scan = nullptr;
  while (scan == nullptr) {
    if (const auto* revolution = sim.Step({}).Get<LidarRevolution>()) scan = revolution->scan;
  }
  // The robot stood still: each beam from the same sensor pose, cast against the walls here.
  const Pose2 sensor = sim.pose().Compose(robot.lidar.mount);
  const Vec2 origin = sensor.translation();
  ASSERT_EQ(scan->ranges_m.size(), 360u);
  for (std::size_t i = 0; i < scan->ranges_m.size(); ++i) {
    const double angle = sensor.yaw_rad + scan->angle_min_rad + i * scan->angle_increment_rad;
    const Vec2 dir(std::cos(angle), std::sin(angle));
    double expected = kInfinity;
    for (const Polygon& wall : sim.geometry().polygons) {
      for (std::size_t k = 0; k < wall.size(); ++k) {
        expected = std::min(expected,
                            RaySegmentDistance(origin, dir, wall[k], wall[(k + 1) % wall.size()]));
      }
    }
    ASSERT_GT(scan->ranges_m[i], 1.0) << "beam " << i;
    EXPECT_NEAR(scan->ranges_m[i], expected, 1e-5) << "beam " << i;
  }
}

// A spawn inside a solid is the world file's bad input, named by its line; one clear of it (a
// footprint 1 mm from the wall's face) is not.
TEST(SimulatorTest, ASpawnInsideASolidIsAnErrorNamingTheSpawnLine) {
  const RobotSpec robot = WafflePi();
  double front = 0.0;  // the footprint's reach ahead of base_link
  for (const Vec2& p : robot.footprint) front = std::max(front, p.x());
  const auto world = [](double spawn_x) {
    return ParseWorldSpec(
        "name: wall\nobstacles:\n  - {type: box, center: [1.05, 0], size: "
        "[0.1, 2]}\nspawn: [" +
            std::to_string(spawn_x) + ", 0, 0]\n",
        "wall.yaml", ".");
  };
  EXPECT_NO_THROW(Simulator(world(1.0 - front - 0.001), robot, SimOptions{}, 1));
  try {
    Simulator sim(world(1.0 - front + 0.01), robot, SimOptions{}, 1);
    ADD_FAILURE() << "a robot started 1 cm inside a wall";
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("wall.yaml:4: spawn: the robot's footprint"),
              std::string::npos)
        << e.what();
  }
  // A start moved from the spawn says so.
  try {
    Simulator sim(world(0.0), robot, SimOptions{}, 1, Pose2{1.0, 0.0, 0.0});
    ADD_FAILURE() << "a start inside a wall";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("moved from the spawn"), std::string::npos) << e.what();
  }
}

// The first contact is where the footprint's front meets the wall's face, when it does.
TEST(SimulatorTest, ContactWithAWallIsRecordedWhereAndWhen) {
  const WorldSpec world = ParseWorldSpec(R"(name: wall
obstacles:
  - {type: box, center: [1.05, 0], size: [0.1, 2]}
spawn: [0, 0, 0]
)",
                                         "wall.yaml", ".");
  const RobotSpec robot = WafflePi();
  double front = 0.0;
  for (const Vec2& p : robot.footprint) front = std::max(front, p.x());
  Simulator sim(world, robot, SimOptions{}, 1);
  while (sim.time_s() < 10.0 && !sim.first_contact()) sim.Step({0.2, 0.0});
  ASSERT_TRUE(sim.first_contact().has_value());
  const ContactEvent& c = *sim.first_contact();
  // On the wall's face, and the footprint's front there, to Box2D's collision skin (each
  // polygon carries a 1 cm radius: b2_polygonRadius).
  EXPECT_NEAR(c.point.x(), 1.0, 0.015);
  EXPECT_NEAR(c.pose.x_m + front, 1.0, 0.025);
  EXPECT_NEAR(c.t_s, sim.time_s(), 1e-12);
  EXPECT_GT(sim.contact_steps(), 0);
}

// A robot driving at a wall sees it closer in the beams that fire later in the revolution.
TEST(SimulatorTest, ScansOfAMovingRobotAreSkewed) {
  WorldSpec world = ParseWorldSpec(R"(name: wall
bounds: [-1, -3, 4, 3]
obstacles:
  - {type: box, center: [3.05, 0], size: [0.1, 6]}
)",
                                   "wall.yaml", ".");
  RobotSpec robot = WafflePi();
  robot.lidar.noise = RangeNoise::kNone;
  SimOptions options;
  Simulator sim(world, robot, options, 1, Pose2{0.0, 0.0, 0.0});
  const base::LaserScan* scan = nullptr;
  Pose2 start;
  int scans = 0;
  while (scans < 5) {  // the first revolutions are spent accelerating
    const StepEvents& events = sim.Step({0.2, 0.0});
    if (const auto* revolution = events.Get<LidarRevolution>()) {
      scan = revolution->scan;
      start = revolution->true_start_pose;
      ++scans;
    }
  }
  ASSERT_NE(scan, nullptr);
  EXPECT_EQ(scan->ranges_m.size(), 360u);
  // At cruise, beam 0 fired at the scan's start, beam 359 0.2 s * 359/360 later, 4 cm closer.
  const double sensor_x = start.x_m - 0.064;
  const double v = sim.drive_state().com_velocity.x();
  EXPECT_NEAR(scan->ranges_m[0], 3.0 - sensor_x, 2e-3);
  const double later = 359.0 / 1800.0;
  EXPECT_NEAR(scan->ranges_m[359], (3.0 - sensor_x - v * later) / std::cos(M_PI / 180.0), 2e-3);
  EXPECT_GT(scan->ranges_m[0] - scan->ranges_m[359], 0.035);
}

}  // namespace
}  // namespace odolab::sim
