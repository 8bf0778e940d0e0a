// Tests for sim/beacon_sensor.h and the world file's `beacons:`: ranges against closed-form
// distances at the exact sample instants, line of sight against the geometry, and the noise,
// bias and dropouts against their stated statistics.
#include "sim/beacon_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mapper/base/input_error.h"
#include "sim/geometry.h"
#include "sim/robot_spec.h"
#include "sim/sensors.h"
#include "sim/world_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// A room with one wall across x = 2 from y = -1 to y = 1 (0.2 m thick): from the origin anchor
// "behind" (4, 0) is behind it, "open" (0, 3) in plain view, "far" 50 m away. 'model' holds the
// model's keys, one "key: value" per line.
std::string Room(const std::string& model) {
  std::string text = R"(name: beacon_room
bounds: [-60, -60, 60, 60]
obstacles:
  - {type: wall, points: [[2.0, -1.0], [2.0, 1.0]], thickness: 0.2}
beacons:
)";
  std::string line;
  for (const char c : model + "\n") {
    if (c != '\n') {
      line += c;
    } else if (!line.empty()) {
      text += "  " + line + "\n";
      line.clear();
    }
  }
  return text + R"(  anchors:
    - {id: behind, position: [4.0, 0.0]}
    - {id: open, position: [0.0, 3.0]}
    - {id: far, position: [-50.0, 0.0]}
)";
}

std::shared_ptr<const Model> RoomModel(const std::string& model) {
  return CompileModel(ParseWorldSpec(Room(model), "room.yaml", "."),
                      LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi")));
}

constexpr char kNoiseFree[] =
    "rate: 10\nnoise_stddev: 0\ndropout: 0\nnlos_dropout: 0\nnlos_bias: 0\nmax_range: 100";

TEST(BeaconSensorTest, NoiseFreeRangesAreTheDistancesAtTheSampleInstants) {
  const auto model = RoomModel(kNoiseFree);
  BeaconSensor sensor(*model, 1);
  // base_link moves along y at 0.5 m/s from (-1, -2), in 5 ms steps, for 2 s.
  const double dt = 0.005;
  int samples = 0;
  for (int k = 0; k < 400; ++k) {
    StepMotion motion;
    motion.t0_s = k * dt;
    motion.t1_s = (k + 1) * dt;
    motion.dt_s = dt;
    motion.pose0 = {-1.0, -2.0 + 0.5 * motion.t0_s, 0.3};
    motion.pose1 = {-1.0, -2.0 + 0.5 * motion.t1_s, 0.3};
    StepEvents events;
    sensor.Step(motion, events);
    const BeaconRanges* ranges = events.Get<BeaconRanges>();
    if (ranges == nullptr) continue;
    EXPECT_NEAR(ranges->stamp_s, samples / 10.0, 1e-12);  // k / rate, exactly
    ASSERT_EQ(ranges->readings.size(), 3u);
    const Vec2 at(-1.0, -2.0 + 0.5 * ranges->stamp_s);
    const Vec2 anchors[] = {{4.0, 0.0}, {0.0, 3.0}, {-50.0, 0.0}};
    for (int a = 0; a < 3; ++a) {
      const BeaconReading& r = ranges->readings[a];
      EXPECT_EQ(r.anchor, a);
      ASSERT_TRUE(r.valid);
      EXPECT_NEAR(r.range_m, (anchors[a] - at).norm(), 1e-9) << a;
      EXPECT_DOUBLE_EQ(r.true_range_m, r.range_m);
    }
    ++samples;
  }
  EXPECT_EQ(samples, 20);  // 2 s at 10 Hz
}

TEST(BeaconSensorTest, LineOfSightFollowsTheWall) {
  const auto model = RoomModel(kNoiseFree);
  Rng rng(3, "beacons");
  // From the origin the wall hides "behind"; from (0, 2.5) the line to (4, 0) crosses x = 1.9
  // at y = 1.31, above the wall's capped end (y = 1.1).
  EXPECT_FALSE(BeaconSensor::Measure(*model, 0, {0.0, 0.0}, rng).line_of_sight);
  EXPECT_TRUE(BeaconSensor::Measure(*model, 0, {0.0, 2.5}, rng).line_of_sight);
  EXPECT_TRUE(BeaconSensor::Measure(*model, 1, {0.0, 0.0}, rng).line_of_sight);
  // An anchor exactly on the robot's position is at range 0 and in sight.
  const BeaconReading on = BeaconSensor::Measure(*model, 1, {0.0, 3.0}, rng);
  EXPECT_TRUE(on.valid);
  EXPECT_EQ(on.range_m, 0.0);
}

TEST(BeaconSensorTest, NoiseBiasAndDropoutsHaveTheirStatedStatistics) {
  const auto model = RoomModel(
      "rate: 10\nnoise_stddev: 0.05\ndropout: 0.02\nnlos_dropout: 0.2\nnlos_bias: 0.3\n"
      "max_range: 30");
  Rng rng(7, "beacons");
  const int n = 40000;
  const Vec2 at(0.0, 0.0);
  for (const int anchor : {0, 1}) {
    const bool los = anchor == 1;
    double sum = 0.0, sum2 = 0.0;
    int valid = 0;
    for (int i = 0; i < n; ++i) {
      const BeaconReading r = BeaconSensor::Measure(*model, anchor, at, rng);
      EXPECT_EQ(r.line_of_sight, los);
      if (!r.valid) continue;
      const double e = r.range_m - r.true_range_m;
      sum += e;
      sum2 += e * e;
      ++valid;
    }
    const double p = los ? 0.02 : 0.2;
    const double dropped = 1.0 - static_cast<double>(valid) / n;
    EXPECT_NEAR(dropped, p, 5.0 * std::sqrt(p * (1 - p) / n)) << anchor;
    const double mean = sum / valid;
    const double var = sum2 / valid - mean * mean;
    // LOS: N(0, 0.05^2). NLOS: N(0, 0.05^2) + Exp(mean 0.3): mean 0.3, variance 0.05^2 + 0.3^2.
    const double want_mean = los ? 0.0 : 0.3;
    const double want_var = 0.05 * 0.05 + (los ? 0.0 : 0.09);
    EXPECT_NEAR(mean, want_mean, 5.0 * std::sqrt(want_var / valid)) << anchor;
    EXPECT_NEAR(std::sqrt(var), std::sqrt(want_var), 0.03 * std::sqrt(want_var)) << anchor;
  }
  // Beyond the maximum range: never a reading.
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(BeaconSensor::Measure(*model, 2, at, rng).valid);
}

TEST(BeaconSensorTest, IsAddedWithAnchorsAndDrawsFromItsOwnStream) {
  const auto with = RoomModel(kNoiseFree);
  SimOptions options;
  options.lidar_enabled = false;
  bool found = false;
  for (const auto& s : MakeSensors(*with, options, 1)) {
    found = found || dynamic_cast<BeaconSensor*>(s.get()) != nullptr;
  }
  EXPECT_TRUE(found);
  const auto without = CompileModel(LoadWorldSpec(odolab::testing::ShippedWorld("empty")),
                                    LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi")));
  for (const auto& s : MakeSensors(*without, options, 1)) {
    EXPECT_EQ(dynamic_cast<BeaconSensor*>(s.get()), nullptr);
  }
  // The same seed, the same readings.
  Rng a(11, "beacons"), b(11, "beacons");
  for (int i = 0; i < 100; ++i) {
    const BeaconReading ra = BeaconSensor::Measure(*with, 0, {0.0, 0.0}, a);
    const BeaconReading rb = BeaconSensor::Measure(*with, 0, {0.0, 0.0}, b);
    EXPECT_EQ(ra.valid, rb.valid);
    EXPECT_EQ(ra.range_m, rb.range_m);
  }
}

TEST(BeaconSensorTest, TheShippedWorldHasFourAnchorsInItsFreeSpace) {
  const auto model = CompileModel(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world")),
                                  LoadRobotSpec(odolab::testing::ShippedRobot("waffle_pi")));
  ASSERT_EQ(model->world.beacons.anchors.size(), 4u);
  // The arena: the outer wall's inner hexagon (../shared/reference/worlds.md section 1).
  const Polygon arena = {{2.9329, 0.0},  {1.4665, 2.54},   {-1.4665, 2.54},
                         {-2.9329, 0.0}, {-1.4665, -2.54}, {1.4665, -2.54}};
  for (const Beacon& b : model->world.beacons.anchors) {
    EXPECT_TRUE(PointInPolygon(b.position, arena)) << b.id;
    EXPECT_FALSE(model->ray_caster->AnySolidNear(b.position, 0.05)) << b.id;
  }
}

// Each bad value is refused with its file, line and key.
TEST(BeaconSensorTest, BadBeaconsAreRefusedNamingTheKey) {
  const auto refuse = [](const std::string& model, const std::string& key) {
    try {
      ParseWorldSpec(Room(model), "room.yaml", ".");
      ADD_FAILURE() << model << " was accepted";
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), "room.yaml") << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refuse("rate: 200", "rate");
  refuse("rate: 0", "rate");
  refuse("dropout: 1", "dropout");
  refuse("nlos_dropout: -0.1", "nlos_dropout");
  refuse("noise_stddev: -1", "noise_stddev");
  refuse("nlos_bias: nan", "nlos_bias");
  refuse("max_range: 0", "max_range");
  refuse("colour: red", "colour");
  EXPECT_THROW(ParseWorldSpec("name: x\nbeacons:\n  anchors: []\n", "w.yaml", "."),
               base::InputError);
  EXPECT_THROW(ParseWorldSpec("name: x\nbeacons:\n  anchors:\n    - {id: a, position: [0, 0]}\n"
                              "    - {id: a, position: [1, 0]}\n",
                              "w.yaml", "."),
               base::InputError);
  EXPECT_THROW(ParseWorldSpec("name: x\nbeacons:\n  anchors:\n    - {id: a, position: [5000, 0]}\n",
                              "w.yaml", "."),
               base::InputError);
}

}  // namespace
}  // namespace odolab::sim
