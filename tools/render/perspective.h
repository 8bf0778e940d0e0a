// A perspective 3D view of a world — the extruded solids, the robot and its LiDAR beams — rendered
// off-screen through OSMesa (Mesa's software OpenGL: no display, no GPU), like the Gazebo
// screenshot a student puts in a lab report. The caller encodes the picture.
#ifndef ODOLAB_TOOLS_RENDER_PERSPECTIVE_H_
#define ODOLAB_TOOLS_RENDER_PERSPECTIVE_H_

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "mapper/base/messages.h"
#include "sim/geometry.h"
#include "sim/world_geometry.h"
#include "tools/render/top_down.h"

namespace odolab::tools {

// A pinhole camera looking from 'eye' at 'target', z up, with a vertical field of view.
struct Camera {
  Eigen::Vector3d eye{0.0, 0.0, 1.0};
  Eigen::Vector3d target{0.0, 0.0, 0.0};
  double fov_y_deg = 40.0;
};

struct PerspectiveOptions {
  int width_px = 1280;
  int height_px = 800;
  double obstacle_height_m = 0.5;  // solids are extruded to this height
  double robot_height_m = 0.141;   // the Waffle Pi's body
  double lidar_height_m = 0.172;   // base_scan above the floor (Waffle Pi URDF)
  int supersampling = 2;           // rendered this many times larger, then area-averaged
};

// The default view: from the south-west, above, framing 'bounds' (world frame, metres).
Camera ObliqueCamera(const sim::Aabb& bounds, double aspect);

// Renders the view; a BGR picture of options.width_px x options.height_px. Rays of 'scan' are
// drawn from 'scan_origin' (the sensor pose) at the LiDAR's height. Throws std::runtime_error
// when OSMesa cannot make a context.
cv::Mat RenderPerspective(const sim::WorldGeometry& geometry, const Camera& camera,
                          const std::optional<RobotOverlay>& robot, const base::LaserScan* scan,
                          const base::Pose2& scan_origin, const PerspectiveOptions& options = {});

// RenderPerspective through ObliqueCamera over the world's bounds: the default view.
cv::Mat RenderOverview(const sim::WorldGeometry& geometry, const std::optional<RobotOverlay>& robot,
                       const base::LaserScan* scan, const base::Pose2& scan_origin,
                       const PerspectiveOptions& options = {});

// Triangulates a simple counter-clockwise polygon by ear clipping; returns index triples.
std::vector<std::array<int, 3>> Triangulate(const sim::Polygon& polygon);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_PERSPECTIVE_H_
