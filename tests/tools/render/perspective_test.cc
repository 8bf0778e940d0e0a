// Tests for tools/render/perspective.h: the OSMesa 3D view against a pinhole projection written
// out here, and the ear-clipping triangulation against polygon areas.
#include "tools/render/perspective.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace odolab::tools {
namespace {

// The pinhole projection of 'p' by 'camera' onto a width x height image (row 0 at the top).
cv::Point2d Project(const Camera& camera, int width, int height, const Eigen::Vector3d& p) {
  const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3d d = p - camera.eye;
  const double focal_px = height / 2.0 / std::tan(camera.fov_y_deg * M_PI / 360.0);
  return {width / 2.0 + focal_px * d.dot(right) / d.dot(forward),
          height / 2.0 - focal_px * d.dot(up) / d.dot(forward)};
}

sim::WorldGeometry Room() {
  sim::WorldGeometry world;
  world.bounds.Extend({-3.0, -3.0});
  world.bounds.Extend({3.0, 3.0});
  return world;
}

TEST(PerspectiveTest, ABoxCoversExactlyWhereItsCornersProject) {
  sim::WorldGeometry empty = Room(), boxed = Room();
  boxed.polygons.push_back(sim::BoxCorners({0.5, 1.0}, 1.0, 0.6, 0.0));
  PerspectiveOptions options;
  const Camera camera =
      ObliqueCamera(empty.bounds, static_cast<double>(options.width_px) / options.height_px);
  const base::Pose2 nowhere{0.0, 0.0, 0.0};
  const cv::Mat a = RenderPerspective(empty, camera, std::nullopt, nullptr, nowhere, options);
  const cv::Mat b = RenderPerspective(boxed, camera, std::nullopt, nullptr, nowhere, options);
  ASSERT_EQ(a.size(), cv::Size(options.width_px, options.height_px));
  cv::Mat difference, grey, mask;
  cv::absdiff(a, b, difference);
  cv::cvtColor(difference, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 8, 255, cv::THRESH_BINARY);
  ASSERT_GT(cv::countNonZero(mask), 100);
  const cv::Rect drawn = cv::boundingRect(mask);
  std::vector<cv::Point2f> corners;
  for (const sim::Vec2& c : boxed.polygons[0]) {
    for (double z : {0.0, options.obstacle_height_m}) {
      const cv::Point2d p = Project(camera, options.width_px, options.height_px, {c.x(), c.y(), z});
      corners.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
  }
  float x0 = corners[0].x, y0 = corners[0].y, x1 = x0, y1 = y0;
  for (const cv::Point2f& c : corners) {
    x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
  }
  const cv::Rect2f expected(x0, y0, x1 - x0, y1 - y0);
  EXPECT_NEAR(drawn.x, expected.x, 2.0) << drawn << " " << expected;
  EXPECT_NEAR(drawn.y, expected.y, 2.0);
  EXPECT_NEAR(drawn.x + drawn.width, expected.x + expected.width, 2.0);
  EXPECT_NEAR(drawn.y + drawn.height, expected.y + expected.height, 2.0);
  // The box hides the floor behind it (the depth test): the floor point straight behind its
  // top-far edge, seen over the box, shows the box, not the floor.
  const cv::Point2d top = Project(camera, options.width_px, options.height_px, {0.5, 1.0, 0.5});
  EXPECT_GT(mask.at<std::uint8_t>(cvRound(top.y), cvRound(top.x)), 0);
  // Far from the box nothing changed.
  const cv::Point2d floor = Project(camera, options.width_px, options.height_px, {-2.5, -2.5, 0.0});
  EXPECT_EQ(mask.at<std::uint8_t>(cvRound(floor.y), cvRound(floor.x)), 0);
}

TEST(PerspectiveTest, BeamsEndAtTheirRanges) {
  const sim::WorldGeometry world = Room();
  PerspectiveOptions options;
  const Camera camera = ObliqueCamera(world.bounds, 1.6);
  base::LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = M_PI / 2.0;
  scan.range_min_m = 0.12;
  scan.range_max_m = 3.5;
  scan.ranges_m = {2.0f, std::numeric_limits<float>::infinity(), 0.0f, 0.0f};  // one beam: +x
  const base::Pose2 sensor{0.0, 0.0, 0.0};
  const cv::Mat image = RenderPerspective(world, camera, std::nullopt, &scan, sensor, options);
  // A beam passes within a pixel of 'p' (the 1-pixel lines are area-averaged): a pixel there is
  // clearly redder than the grey floor.
  const auto red = [&](const Eigen::Vector3d& p) {
    const cv::Point2d q = Project(camera, options.width_px, options.height_px, p);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Vec3b bgr = image.at<cv::Vec3b>(cvRound(q.y) + dy, cvRound(q.x) + dx);
        if (bgr[2] > bgr[1] + 40) return true;
      }
    }
    return false;
  };
  const double z = options.lidar_height_m;
  EXPECT_TRUE(red({1.0, 0.0, z}));   // along the beam
  EXPECT_TRUE(red({1.9, 0.0, z}));   // near its end
  EXPECT_FALSE(red({2.3, 0.0, z}));  // past its end
  EXPECT_FALSE(red({0.0, 1.0, z}));  // the no-return beam is not drawn
}

TEST(PerspectiveTest, TriangulationCoversANonConvexPolygon) {
  // An L: 6 vertices, counter-clockwise, area 3.
  const sim::Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const auto triangles = Triangulate(l);
  ASSERT_EQ(triangles.size(), 4u);
  double area = 0.0;
  for (const auto& t : triangles) {
    const double a = sim::SignedArea({l[t[0]], l[t[1]], l[t[2]]});
    EXPECT_GT(a, 0.0);  // each counter-clockwise, none outside (they would overlap: area > 3)
    area += a;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

}  // namespace
}  // namespace odolab::tools
