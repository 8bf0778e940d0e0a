#include "tools/render/perspective.h"

#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace odolab::tools {
namespace {

using Vec3 = Eigen::Vector3d;

// OpenGL's perspective and look-at matrices (as gluPerspective and gluLookAt), column-major.
Eigen::Matrix4d Perspective(double fov_y_rad, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(fov_y_rad / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// Flat shading computed here (no GL lighting state): ambient plus one directional light.
void Shade(const Vec3& rgb, const Vec3& normal) {
  static const Vec3 light = Vec3(-0.4, -0.6, 0.9).normalized();
  const Vec3 c = rgb * (0.45 + 0.55 * std::max(0.0, normal.normalized().dot(light)));
  glColor3d(c.x(), c.y(), c.z());
}

// Sides and top of a polygon extruded from z0 to z1.
void Extrude(const sim::Polygon& polygon, double z0, double z1, const Vec3& rgb) {
  const std::size_t n = polygon.size();
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < n; ++i) {
    const sim::Vec2& a = polygon[i];
    const sim::Vec2& b = polygon[(i + 1) % n];
    Shade(rgb, Vec3(b.y() - a.y(), a.x() - b.x(), 0.0));  // outward for counter-clockwise
    glVertex3d(a.x(), a.y(), z0);
    glVertex3d(b.x(), b.y(), z0);
    glVertex3d(b.x(), b.y(), z1);
    glVertex3d(a.x(), a.y(), z1);
  }
  glEnd();
  Shade(rgb, Vec3::UnitZ());
  glBegin(GL_TRIANGLES);
  for (const auto& t : Triangulate(polygon)) {
    for (int k : t) glVertex3d(polygon[k].x(), polygon[k].y(), z1);
  }
  glEnd();
}

void Outline(const sim::Polygon& polygon, double z, const Vec3& rgb) {
  glColor3d(rgb.x(), rgb.y(), rgb.z());
  glBegin(GL_LINE_LOOP);
  for (const sim::Vec2& p : polygon) glVertex3d(p.x(), p.y(), z);
  glEnd();
}

sim::Polygon Circle(const sim::Vec2& center, double radius_m) {
  constexpr int kSides = 48;
  sim::Polygon polygon;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * M_PI * i / kSides;
    polygon.push_back(center + radius_m * sim::Vec2(std::cos(a), std::sin(a)));
  }
  return polygon;
}

struct ContextDeleter {
  void operator()(osmesa_context* context) const {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbind before destroying
    OSMesaDestroyContext(context);
  }
};

}  // namespace

std::vector<std::array<int, 3>> Triangulate(const sim::Polygon& polygon) {
  std::vector<int> left(polygon.size());
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> triangles;
  const auto inside = [&](const sim::Vec2& p, const sim::Vec2& a, const sim::Vec2& b,
                          const sim::Vec2& c) {
    return sim::Cross(b - a, p - a) >= 0.0 && sim::Cross(c - b, p - b) >= 0.0 &&
           sim::Cross(a - c, p - c) >= 0.0;
  };
  while (left.size() > 3) {
    const std::size_t n = left.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int ia = left[(i + n - 1) % n], ib = left[i], ic = left[(i + 1) % n];
      const sim::Vec2 &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      if (sim::Cross(b - a, c - b) <= 0.0) continue;  // reflex or straight: not an ear
      bool empty = true;
      for (int j : left) {
        if (j != ia && j != ib && j != ic && inside(polygon[j], a, b, c)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.push_back({ia, ib, ic});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) break;  // degenerate (collinear) remainder: nothing with area is left
  }
  if (left.size() == 3) triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

Camera ObliqueCamera(const sim::Aabb& bounds, double aspect) {
  const sim::Vec2 center = (bounds.min + bounds.max) / 2.0;
  const sim::Vec2 size = bounds.max - bounds.min;
  Camera camera;
  camera.target = Vec3(center.x(), center.y(), 0.0);
  // Far enough that the bounds' diagonal fits the narrower field of view.
  const double half_fov = camera.fov_y_deg * M_PI / 360.0;
  const double fit = std::hypot(size.x(), size.y()) / 2.0 /
                     std::tan(std::min(half_fov, std::atan(std::tan(half_fov) * aspect)));
  camera.eye = camera.target + 0.8 * fit * Vec3(-0.35, -0.75, 0.85).normalized();
  return camera;
}

cv::Mat RenderPerspective(const sim::WorldGeometry& geometry, const Camera& camera,
                          const std::optional<RobotOverlay>& robot, const base::LaserScan* scan,
                          const base::Pose2& scan_origin, const PerspectiveOptions& options) {
  const int s = std::max(1, options.supersampling);
  const int width = options.width_px * s, height = options.height_px * s;
  std::unique_ptr<osmesa_context, ContextDeleter> context(
      OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!context) throw std::runtime_error("OSMesa could not create an OpenGL context");
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(context.get(), pixels.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw std::runtime_error("OSMesa could not bind a " + std::to_string(width) + " x " +
                             std::to_string(height) + " buffer");
  }
  const double distance = (camera.target - camera.eye).norm();
  const Eigen::Matrix4d projection =
      Perspective(camera.fov_y_deg * M_PI / 180.0, static_cast<double>(width) / height,
                  distance / 100.0, distance * 10.0);
  const Eigen::Matrix4d view = LookAt(camera.eye, camera.target, Vec3::UnitZ());
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());
  glClearColor(0.86f, 0.90f, 0.95f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_POLYGON_OFFSET_FILL);  // lines drawn on faces stay visible
  glPolygonOffset(1.0f, 1.0f);
  glLineWidth(static_cast<float>(s));

  // The floor over the world's bounds with a 1 m grid.
  const sim::Aabb& b = geometry.bounds;
  const Vec3 floor(0.80, 0.79, 0.74);
  Shade(floor, Vec3::UnitZ());
  glBegin(GL_QUADS);
  glVertex3d(b.min.x(), b.min.y(), 0.0);
  glVertex3d(b.max.x(), b.min.y(), 0.0);
  glVertex3d(b.max.x(), b.max.y(), 0.0);
  glVertex3d(b.min.x(), b.max.y(), 0.0);
  glEnd();
  glColor3d(0.66, 0.65, 0.61);
  glBegin(GL_LINES);
  for (double x = std::ceil(b.min.x()); x <= b.max.x(); x += 1.0) {
    glVertex3d(x, b.min.y(), 0.0);
    glVertex3d(x, b.max.y(), 0.0);
  }
  for (double y = std::ceil(b.min.y()); y <= b.max.y(); y += 1.0) {
    glVertex3d(b.min.x(), y, 0.0);
    glVertex3d(b.max.x(), y, 0.0);
  }
  glEnd();

  // The solids, extruded, with their top edges outlined.
  const Vec3 solid(0.56, 0.62, 0.72), edge(0.25, 0.28, 0.33);
  const double h = options.obstacle_height_m;
  for (const sim::Polygon& polygon : geometry.polygons) {
    Extrude(polygon, 0.0, h, solid);
    Outline(polygon, h, edge);
  }
  for (const sim::Disc& disc : geometry.discs) {
    const sim::Polygon circle = Circle(disc.center, disc.radius_m);
    Extrude(circle, 0.0, h, solid);
    Outline(circle, h, edge);
  }

  // The robot's body and its LiDAR turret.
  if (robot && robot->robot != nullptr) {
    sim::Polygon body;
    for (const sim::Vec2& p : robot->robot->footprint) {
      const base::Pose2 q = robot->base_pose.Compose({p.x(), p.y(), 0.0});
      body.emplace_back(q.x_m, q.y_m);
    }
    if (sim::SignedArea(body) < 0.0) std::reverse(body.begin(), body.end());
    Extrude(body, 0.0, options.robot_height_m, Vec3(0.22, 0.22, 0.26));
    const base::Pose2 nose = robot->base_pose.Compose({0.12, 0.0, 0.0});
    glColor3d(0.95, 0.75, 0.1);  // the heading
    glBegin(GL_LINES);
    glVertex3d(robot->base_pose.x_m, robot->base_pose.y_m, options.robot_height_m);
    glVertex3d(nose.x_m, nose.y_m, options.robot_height_m);
    glEnd();
  }
  const double z = options.lidar_height_m;
  if (robot || scan != nullptr) {
    Extrude(Circle({scan_origin.x_m, scan_origin.y_m}, 0.035), options.robot_height_m, z + 0.01,
            Vec3(0.1, 0.1, 0.1));
  }

  // The beams that returned, from the sensor to their hits.
  if (scan != nullptr) {
    glColor3d(0.9, 0.12, 0.1);
    glBegin(GL_LINES);
    for (std::size_t i = 0; i < scan->ranges_m.size(); ++i) {
      const double r = scan->ranges_m[i];
      if (!base::IsReturn(scan->ranges_m[i], *scan)) continue;
      const double a = scan_origin.yaw_rad + scan->angle_min_rad + i * scan->angle_increment_rad;
      glVertex3d(scan_origin.x_m, scan_origin.y_m, z);
      glVertex3d(scan_origin.x_m + r * std::cos(a), scan_origin.y_m + r * std::sin(a), z);
    }
    glEnd();
  }
  glFinish();

  // OSMesa's rows run bottom-up; images run top-down.
  cv::Mat rgba(height, width, CV_8UC4, pixels.data()), bgr, flipped, out;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  cv::flip(bgr, flipped, 0);
  cv::resize(flipped, out, cv::Size(options.width_px, options.height_px), 0, 0, cv::INTER_AREA);
  return out;
}

cv::Mat RenderOverview(const sim::WorldGeometry& geometry, const std::optional<RobotOverlay>& robot,
                       const base::LaserScan* scan, const base::Pose2& scan_origin,
                       const PerspectiveOptions& options) {
  const double aspect = static_cast<double>(options.width_px) / options.height_px;
  return RenderPerspective(geometry, ObliqueCamera(geometry.bounds, aspect), robot, scan,
                           scan_origin, options);
}

}  // namespace odolab::tools
