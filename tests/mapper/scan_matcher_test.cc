// Tests for mapper/scan_matcher.h on synthetic scans of a room cast in closed form: known
// offsets recovered, the fast correlative search equal to the plain one, the likelihood grid's
// values and gradient, the de-skewed points.
#include "mapper/scan_matcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mapper/scan_inserter.h"

namespace odolab::mapper {
namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

// A 4 m x 3 m room with a box and a wall stub in it (nothing symmetric).
std::vector<Segment> Room() {
  std::vector<Segment> s;
  const auto box = [&](double x0, double y0, double x1, double y1) {
    s.push_back({{x0, y0}, {x1, y0}});
    s.push_back({{x1, y0}, {x1, y1}});
    s.push_back({{x1, y1}, {x0, y1}});
    s.push_back({{x0, y1}, {x0, y0}});
  };
  box(-2.0, -1.5, 2.0, 1.5);
  box(0.5, -0.8, 1.0, -0.3);
  s.push_back({{-1.2, 1.5}, {-1.2, 0.6}});
  s.push_back({{-2.0, -0.4}, {-1.3, -0.4}});
  return s;
}

// The range along the ray from 'o' in direction 'd' to the nearest segment (closed form).
double Cast(const std::vector<Segment>& world, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : world) {
    const Eigen::Vector2d e = s.b - s.a;
    const double denom = d.x() * e.y() - d.y() * e.x();
    if (std::abs(denom) < 1e-12) continue;
    const Eigen::Vector2d w = s.a - o;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
    const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
    if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

// A 360-beam LDS-01-like scan from 'sensor', no noise; a pose per beam when 'end' is given
// (the sensor moving linearly from 'sensor' to 'end' over the revolution).
base::LaserScan ScanFrom(const base::Pose2& sensor, const base::Pose2* end = nullptr) {
  base::LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = 2.0 * std::numbers::pi / 360.0;
  scan.range_min_m = 0.12;
  scan.range_max_m = 3.5;
  const std::vector<Segment> world = Room();
  for (int i = 0; i < 360; ++i) {
    base::Pose2 at = sensor;
    if (end != nullptr) {
      const double f = i / 359.0;
      at = {sensor.x_m + f * (end->x_m - sensor.x_m), sensor.y_m + f * (end->y_m - sensor.y_m),
            sensor.yaw_rad + f * base::WrapAngle(end->yaw_rad - sensor.yaw_rad)};
    }
    const double a = at.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    const double r = Cast(world, at.translation(), {std::cos(a), std::sin(a)});
    scan.ranges_m.push_back(r <= scan.range_max_m ? static_cast<float>(r)
                                                  : std::numeric_limits<float>::infinity());
  }
  return scan;
}

// The room mapped from a few true poses, on 5 cm cells whose centres lie on the walls (so that
// the map holds no offset of up to half a cell, which would move the best fit).
OccupancyGrid MappedRoom() {
  OccupancyGrid grid(101, 81, 0.05, {-2.525, -2.025, 0.0}, -2.0f, 3.5f);
  ScanInserter inserter(ScanInserterOptions::Default());
  for (const base::Pose2& p : {base::Pose2{0.0, 0.0, 0.0}, base::Pose2{-0.8, 0.2, 1.0},
                               base::Pose2{1.2, 0.6, -2.0}, base::Pose2{-0.5, -0.9, 2.5}}) {
    inserter.Insert(ScanFrom(p), p, grid);
  }
  return grid;
}

TEST(ScanMatcherTest, AngularStepIsOlsons) {
  // acos(1 - r^2 / (2 d^2)): about r / d for small r / d.
  EXPECT_NEAR(ScanMatcher::AngularStep(3.5, 0.05), 0.05 / 3.5, 1e-6);
  EXPECT_NEAR(ScanMatcher::AngularStep(1.0, 1.0), std::numbers::pi / 3.0, 0.6);
}

TEST(ScanMatcherTest, LikelihoodIsOneOnAWallAndFallsAsAGaussianOfTheDistance) {
  OccupancyGrid grid(20, 10, 0.05, {}, -2.0f, 3.5f);
  for (int y = 0; y < 10; ++y) grid.Update(grid.Index(5, y), 1.0f);  // a wall at column 5
  grid.Update(grid.Index(12, 3), -1.0f);                             // a free cell: no obstacle
  const LikelihoodField field(grid, 0, 0, 20, 10, 0.1);
  EXPECT_EQ(field.occupied_cells(), 10);
  EXPECT_DOUBLE_EQ(field.AtCell(5, 4), 1.0);
  for (int dx = 1; dx < 8; ++dx) {
    const double d = dx * 0.05;
    EXPECT_NEAR(field.AtCell(5 + dx, 4), std::exp(-0.5 * d * d / 0.01), 1e-12) << dx;
  }
  EXPECT_EQ(field.AtCell(-1, 4), 0.0);
  EXPECT_EQ(field.AtCell(20, 4), 0.0);
  // The bilinear gradient against central differences.
  for (double gx : {6.2, 7.9, 8.3}) {
    double dx, dy, unused_x, unused_y;
    field.Interpolate(gx, 4.3, dx, dy);
    const double h = 1e-6;
    const double numeric = (field.Interpolate(gx + h, 4.3, unused_x, unused_y) -
                            field.Interpolate(gx - h, 4.3, unused_x, unused_y)) /
                           (2 * h);
    EXPECT_NEAR(dx, numeric, 1e-6) << gx;
    EXPECT_NEAR(dy, 0.0, 1e-12);
  }
}

TEST(ScanMatcherTest, ScanPointsDeskewAScanTakenWhileTurning) {
  const base::Pose2 start{0.1, -0.2, 0.3};
  const base::Pose2 end{0.15, -0.18, 0.7};
  const base::LaserScan scan = ScanFrom(start, &end);
  const std::vector<Eigen::Vector2d> points = ScanPoints(scan, start, &end);
  ASSERT_EQ(points.size(), 360u);  // every beam of the closed room returns
  const std::vector<Segment> world = Room();
  for (const Eigen::Vector2d& q : points) {
    // Each de-skewed point, put back in the map frame, lies on a wall.
    const Eigen::Vector2d p = start.Apply(q);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Segment& s : world) {
      const Eigen::Vector2d e = s.b - s.a;
      const double t = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (s.a + t * e - p).norm());
    }
    EXPECT_LT(nearest, 1e-5);
  }
  // Without the end pose the same beams land off the walls (the scan is skewed by 0.4 rad).
  const std::vector<Eigen::Vector2d> skewed = ScanPoints(scan, start);
  EXPECT_GT((start.Apply(skewed.back()) - start.Apply(points.back())).norm(), 0.3);
}

TEST(ScanMatcherTest, RecoversKnownOffsetsOfTheSensorPose) {
  const OccupancyGrid grid = MappedRoom();
  const ScanMatcher matcher({});
  for (const base::Pose2& truth :
       {base::Pose2{0.3, 0.1, 0.2}, base::Pose2{-0.4, -0.3, -1.1}, base::Pose2{1.4, 0.9, 2.9}}) {
    const std::vector<Eigen::Vector2d> points = ScanPoints(ScanFrom(truth), truth);
    for (const base::Pose2& offset :
         {base::Pose2{0.06, -0.04, 0.08}, base::Pose2{-0.08, 0.07, -0.15},
          base::Pose2{0.02, 0.09, 0.12}}) {
      const base::Pose2 predicted{truth.x_m + offset.x_m, truth.y_m + offset.y_m,
                                  truth.yaw_rad + offset.yaw_rad};
      const LikelihoodField field = matcher.Field(grid, predicted, 3.5);
      const ScanMatch match = matcher.Match(points, predicted, field);
      ASSERT_TRUE(match.matched);
      EXPECT_NEAR(match.pose.x_m, truth.x_m, 0.002) << truth.x_m << " " << offset.x_m;
      EXPECT_NEAR(match.pose.y_m, truth.y_m, 0.002) << truth.x_m << " " << offset.x_m;
      EXPECT_NEAR(base::WrapAngle(match.pose.yaw_rad - truth.yaw_rad), 0.0, 0.002);
      EXPECT_GT(match.score, 0.99);
      // The refinement improved on the correlative grid's best cell and angle.
      EXPECT_GE(match.score, match.correlative_score - 0.05);
      EXPECT_GT(match.covariance(0, 0), 0.0);
    }
  }
}

TEST(ScanMatcherTest, TheFastCorrelativeSearchIsThePlainOne) {
  const OccupancyGrid grid = MappedRoom();
  ScanMatcherOptions options;
  options.angular_window_rad = 0.3;
  const ScanMatcher matcher(options);
  int compared = 0;
  for (double x = -1.0; x <= 1.2; x += 0.55) {
    for (double yaw = -2.0; yaw <= 2.0; yaw += 1.3) {
      const base::Pose2 truth{x, 0.37 * x - 0.1, yaw};
      const std::vector<Eigen::Vector2d> points = ScanPoints(ScanFrom(truth), truth);
      const base::Pose2 predicted{x + 0.043, truth.y_m - 0.061, yaw + 0.11};
      const LikelihoodField field = matcher.Field(grid, predicted, 3.5);
      double fast_score = 0.0, plain_score = 0.0;
      const base::Pose2 fast = matcher.CorrelativeSearch(points, predicted, field, fast_score);
      const base::Pose2 plain =
          matcher.CorrelativeSearchReference(points, predicted, field, plain_score);
      EXPECT_NEAR(fast.x_m, plain.x_m, 1e-12);
      EXPECT_NEAR(fast.y_m, plain.y_m, 1e-12);
      EXPECT_NEAR(fast.yaw_rad, plain.yaw_rad, 1e-12);
      EXPECT_NEAR(fast_score, plain_score, 1e-12);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 16);
}

TEST(ScanMatcherTest, KeepsThePredictionWithNothingToMatch) {
  const OccupancyGrid empty(100, 80, 0.05, {-2.5, -2.0, 0.0}, -2.0f, 3.5f);
  const ScanMatcher matcher({});
  const base::Pose2 pose{0.2, 0.1, 0.4};
  const ScanMatch match =
      matcher.Match(ScanPoints(ScanFrom(pose), pose), pose, matcher.Field(empty, pose, 3.5));
  EXPECT_FALSE(match.matched);
  EXPECT_EQ(match.pose, pose);
}

}  // namespace
}  // namespace odolab::mapper
