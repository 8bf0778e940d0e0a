// Tests for sim/lidar.h: ranges against closed-form geometry, conventions, noise, determinism.
#include "sim/lidar.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>

#include "sim/world_geometry.h"
#include "sim/world_spec.h"

namespace odolab::sim {
namespace {

// A 6 m square room (inner faces at +-3) and one pillar r 0.2 at (1.5, 0).
constexpr char kRoom[] = R"(name: room
obstacles:
  - {type: wall, points: [[-3.1, -3.1], [3.1, -3.1], [3.1, 3.1], [-3.1, 3.1]], thickness: 0.2, closed: true}
  - {type: circle, center: [1.5, 0.0], radius: 0.2}
)";

class LidarTest : public ::testing::Test {
 protected:
  LidarTest()
      : geometry_(BuildWorldGeometry(ParseWorldSpec(kRoom, "room.yaml", "."))), caster_(geometry_) {
    spec_.noise = RangeNoise::kNone;  // LidarSpec defaults are the LDS-01's
  }
  WorldGeometry geometry_;
  RayCaster caster_;
  LidarSpec spec_;
};

TEST_F(LidarTest, MetadataIsTheLds01s) {
  const Lidar lidar(spec_, caster_);
  const base::LaserScan scan = lidar.EmptyScan(2.0);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 2.0);
  EXPECT_DOUBLE_EQ(scan.angle_min_rad, 0.0);
  EXPECT_DOUBLE_EQ(scan.angle_increment_rad, 2.0 * M_PI / 360.0);  // no duplicated 0 / 2 pi beam
  EXPECT_DOUBLE_EQ(scan.time_increment_s, 1.0 / 1800.0);           // 360 beams at 5 Hz
  EXPECT_DOUBLE_EQ(scan.scan_time_s, 0.2);
  EXPECT_DOUBLE_EQ(scan.range_min_m, 0.12);
  EXPECT_DOUBLE_EQ(scan.range_max_m, 3.5);
}

TEST_F(LidarTest, RangesMatchClosedFormFromTheMount) {
  const Lidar lidar(spec_, caster_);
  // base_link at (-1, 0.5) facing +y (yaw pi/2): the sensor sits 0.064 m behind, at (-1, 0.436).
  const base::Pose2 base{-1.0, 0.5, M_PI / 2.0};
  const base::Pose2 sensor = lidar.SensorPose(base);
  EXPECT_NEAR(sensor.x_m, -1.0, 1e-12);
  EXPECT_NEAR(sensor.y_m, 0.436, 1e-12);
  Rng rng(1, "lidar");
  const base::LaserScan scan = lidar.Scan(base, 0.0, rng);
  ASSERT_EQ(scan.ranges_m.size(), 360u);
  // Beam 0 points along the robot's heading (+y): the wall y = 3 is 2.564 m away.
  EXPECT_NEAR(scan.ranges_m[0], 3.0 - 0.436, 1e-6);
  // Beam 90 points to the robot's left (-x): the wall x = -3 is 2 m away.
  EXPECT_NEAR(scan.ranges_m[90], 2.0, 1e-6);
  // Beam 270 points right (+x) at y = 0.436: it passes the pillar (0.436 > 0.2) and would meet
  // x = 3 at 4 m, beyond range_max.
  EXPECT_TRUE(std::isinf(scan.ranges_m[270]));
  // Beam 30 points at 120 deg in the world: 2.564 m to y = 3 over sin 120 deg -> 2.9606 m.
  EXPECT_NEAR(scan.ranges_m[30], 2.564 / std::sin(M_PI / 3.0), 1e-6);
}

TEST_F(LidarTest, CircleRangeMatchesClosedForm) {
  const Lidar lidar(spec_, caster_);
  // Sensor at the origin facing +x (base at (0.064, 0)); beam k at k degrees meets the pillar
  // (1.5, 0) r 0.2 at t = 1.5 cos a - sqrt(0.04 - (1.5 sin a)^2).
  Rng rng(1, "lidar");
  const base::LaserScan scan = lidar.Scan({0.064, 0.0, 0.0}, 0.0, rng);
  for (const int k : {0, 3, 7, 357}) {
    const double a = k * M_PI / 180.0;
    const double s = 1.5 * std::sin(a);
    EXPECT_NEAR(scan.ranges_m[k], 1.5 * std::cos(a) - std::sqrt(0.04 - s * s), 1e-6) << k;
  }
  // Beam 8 (8 deg) passes the pillar: 1.5 sin 8 deg = 0.209 > 0.2, so it reaches x = 3.
  EXPECT_NEAR(scan.ranges_m[8], 3.0 / std::cos(8 * M_PI / 180.0), 1e-6);
}

TEST_F(LidarTest, NoReturnIsInfinityOrZero) {
  // In the middle of an empty floor no beam returns.
  const WorldGeometry empty = BuildWorldGeometry(ParseWorldSpec("name: e\n", "e.yaml", "."));
  const RayCaster caster(empty);
  Rng rng(1, "lidar");
  const base::LaserScan inf_scan = Lidar(spec_, caster).Scan({}, 0.0, rng);
  for (const float r : inf_scan.ranges_m) EXPECT_TRUE(std::isinf(r) && r > 0);
  LidarSpec zero = spec_;
  zero.no_return = NoReturn::kZero;
  const base::LaserScan zero_scan = Lidar(zero, caster).Scan({}, 0.0, rng);
  for (const float r : zero_scan.ranges_m) EXPECT_EQ(r, 0.0f);
}

TEST_F(LidarTest, TargetsCloserThanRangeMinReadZero) {
  const Lidar lidar(spec_, caster_);
  Rng rng(1, "lidar");
  // Sensor 0.1 m from the pillar's surface x = 1.3, facing it.
  const base::LaserScan near = lidar.Scan({1.2 + 0.064, 0.0, 0.0}, 0.0, rng);
  EXPECT_EQ(near.ranges_m[0], 0.0f);
  // 0.13 m away it reads.
  const base::LaserScan ok = lidar.Scan({1.17 + 0.064, 0.0, 0.0}, 0.0, rng);
  EXPECT_NEAR(ok.ranges_m[0], 0.13, 1e-6);
}

TEST_F(LidarTest, SensorInsideAnObstacleReadsZeroOnEveryBeam) {
  const Lidar lidar(spec_, caster_);
  Rng rng(1, "lidar");
  const base::LaserScan scan = lidar.Scan({1.5 + 0.064, 0.0, 0.0}, 0.0, rng);
  for (const float r : scan.ranges_m) EXPECT_EQ(r, 0.0f);
  EXPECT_EQ(lidar.TrueRange(0, {1.5 + 0.064, 0.0, 0.0}), 0.0);
}

// TrueRange places the beam's origin with the heading's cosine and sine it already took; it is
// the cast from base_pose.Apply(mount) bit for bit (the one rotation of odolab,
// mapper/base/pose2.h).
TEST_F(LidarTest, TrueRangeIsTheCastFromTheMountAppliedBitForBit) {
  spec_.mount = {-0.064, 0.013, 0.0};
  const Lidar lidar(spec_, caster_);
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const base::Pose2 base{-2.5 + 0.0025 * k, 1.9 * std::sin(0.37 * k), 0.0137 * k - 13.0};
    const int beam = (k * 37) % spec_.beams;
    const Vec2 yaw(std::cos(base.yaw_rad), std::sin(base.yaw_rad));
    const Vec2 origin = base.Apply(spec_.mount.translation());
    if (caster_.IsInsideSolid(origin)) continue;
    const double angle = spec_.mount.yaw_rad + spec_.angle_min + beam * spec_.angle_increment();
    const Vec2 local(std::cos(angle), std::sin(angle));
    const Vec2 direction(yaw.x() * local.x() - yaw.y() * local.y(),
                         yaw.y() * local.x() + yaw.x() * local.y());
    const double want = caster_.Cast(origin, direction, spec_.range_max);
    const double got = lidar.TrueRange(beam, base);
    EXPECT_EQ(std::memcmp(&want, &got, sizeof got), 0) << k;
    ++compared;
  }
  EXPECT_GT(compared, 1500);
}

// Two beams at once are each beam's TrueRange, bit for bit: successive beams from poses a step
// apart, and beams from unrelated poses.
TEST_F(LidarTest, TrueRangesAreEachBeamsTrueRangeBitForBit) {
  spec_.mount = {-0.064, 0.013, 0.0};
  const Lidar lidar(spec_, caster_);
  int finite = 0;
  for (int k = 0; k < 4000; ++k) {
    const base::Pose2 a{-2.5 + 0.00125 * k, 1.9 * std::sin(0.37 * k), 0.0137 * k - 13.0};
    const base::Pose2 b = k % 5 == 0
                              ? base::Pose2{1.0 - 0.0005 * k, -0.3, 0.9 * k}
                              : base::Pose2{a.x_m + 0.001, a.y_m - 0.0004, a.yaw_rad + 0.002};
    const std::array<int, 2> beams = {(k * 37) % spec_.beams, (k * 37 + 1) % spec_.beams};
    const std::array<Vec2, 2> headings = {Vec2(std::cos(a.yaw_rad), std::sin(a.yaw_rad)),
                                          Vec2(std::cos(b.yaw_rad), std::sin(b.yaw_rad))};
    std::array<double, 2> got;
    lidar.TrueRanges(beams, {a, b}, headings, got);
    const double want_a = lidar.TrueRange(beams[0], a, headings[0]);
    const double want_b = lidar.TrueRange(beams[1], b, headings[1]);
    ASSERT_EQ(std::memcmp(&got[0], &want_a, sizeof want_a), 0) << k;
    ASSERT_EQ(std::memcmp(&got[1], &want_b, sizeof want_b), 0) << k;
    finite += std::isfinite(want_a) && want_a > 0.0;
  }
  EXPECT_GT(finite, 1000);
}

TEST_F(LidarTest, GaussianNoiseHasTheConfiguredSpread) {
  spec_.noise = RangeNoise::kGaussian;
  spec_.noise_stddev = 0.01;
  const Lidar lidar(spec_, caster_);
  Rng rng(3, "lidar");
  // Beam 90 from the origin sees the wall y = 3 at 3 m; 2000 scans give 2000 samples.
  double sum = 0, sum_sq = 0;
  constexpr int kScans = 2000;
  for (int i = 0; i < kScans; ++i) {
    const double r = lidar.Scan({0.064, 0.0, 0.0}, 0.0, rng).ranges_m[90];
    sum += r;
    sum_sq += r * r;
  }
  const double mean = sum / kScans;
  const double stddev = std::sqrt(sum_sq / kScans - mean * mean);
  EXPECT_NEAR(mean, 3.0, 5 * 0.01 / std::sqrt(kScans));
  EXPECT_NEAR(stddev, 0.01, 5 * 0.01 / std::sqrt(2.0 * kScans));
}

TEST_F(LidarTest, DatasheetNoiseGrowsWithRange) {
  spec_.noise = RangeNoise::kDatasheet;
  const Lidar lidar(spec_, caster_);
  EXPECT_DOUBLE_EQ(lidar.NoiseStddev(0.3), 0.010);
  EXPECT_DOUBLE_EQ(lidar.NoiseStddev(2.0), 0.07);
  EXPECT_DOUBLE_EQ(lidar.NoiseStddev(3.5), 0.035 * 3.5);
}

TEST_F(LidarTest, NoisyRangesStayWithinTheRatedInterval) {
  spec_.noise = RangeNoise::kGaussian;
  spec_.noise_stddev = 0.5;  // absurdly noisy so that clamping is exercised
  const Lidar lidar(spec_, caster_);
  Rng rng(4, "lidar");
  for (int i = 0; i < 50; ++i) {
    for (const float r : lidar.Scan({-2.5, 0.0, 0.0}, 0.0, rng).ranges_m) {
      if (std::isinf(r) || r == 0.0f) continue;
      EXPECT_GE(r, 0.12f);
      EXPECT_LE(r, 3.5f);
    }
  }
}

TEST_F(LidarTest, NoisyScansAreDeterministicPerSeed) {
  spec_.noise = RangeNoise::kDatasheet;
  const Lidar lidar(spec_, caster_);
  Rng a(7, "lidar"), b(7, "lidar"), c(8, "lidar");
  const auto scan_a = lidar.Scan({0.3, -0.4, 1.0}, 0.0, a);
  const auto scan_b = lidar.Scan({0.3, -0.4, 1.0}, 0.0, b);
  const auto scan_c = lidar.Scan({0.3, -0.4, 1.0}, 0.0, c);
  EXPECT_EQ(scan_a.ranges_m, scan_b.ranges_m);
  EXPECT_NE(scan_a.ranges_m, scan_c.ranges_m);
}

TEST_F(LidarTest, OneVariatePerBeamKeepsTheStreamAlignedWhateverTheBeamsHit) {
  spec_.noise = RangeNoise::kGaussian;
  const Lidar lidar(spec_, caster_);
  // Two scans from different places consume the same amount of noise, so the scan after them
  // is the same.
  Rng a(5, "lidar"), b(5, "lidar");
  lidar.Scan({0.0, 0.0, 0.0}, 0.0, a);
  lidar.Scan({1.5 + 0.064, 0.0, 0.0}, 0.0, b);  // inside the pillar: every beam reads 0
  EXPECT_EQ(lidar.Scan({-1.0, 1.0, 0.5}, 0.0, a).ranges_m,
            lidar.Scan({-1.0, 1.0, 0.5}, 0.0, b).ranges_m);
}

TEST_F(LidarTest, MeasureBeamMatchesTheWholeScan) {
  spec_.noise = RangeNoise::kGaussian;
  const Lidar lidar(spec_, caster_);
  Rng a(6, "lidar"), b(6, "lidar");
  const base::Pose2 pose{0.2, 0.1, -0.3};
  const base::LaserScan scan = lidar.Scan(pose, 0.0, a);
  for (int i = 0; i < 360; ++i) EXPECT_EQ(lidar.MeasureBeam(i, pose, b), scan.ranges_m[i]) << i;
}

}  // namespace
}  // namespace odolab::sim
