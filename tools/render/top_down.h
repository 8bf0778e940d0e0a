// Top-down pictures of a world: floor zones, solids, the robot, LiDAR beams, a 1 m grid and a
// scale bar. OpenCV (core + imgproc) draws; the caller encodes.
#ifndef ODOLAB_TOOLS_RENDER_TOP_DOWN_H_
#define ODOLAB_TOOLS_RENDER_TOP_DOWN_H_

#include <opencv2/core.hpp>
#include <optional>

#include "mapper/base/messages.h"
#include "sim/geometry.h"
#include "sim/robot_spec.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"

namespace odolab::tools {

struct TopDownOptions {
  double pixels_per_m = 100.0;  // lowered automatically to keep the picture within max_side_px
  int max_side_px = 2000;
  int margin_px = 40;
  bool draw_grid = true;  // light lines every metre
};

// Maps world metres to image pixels (row 0 at the top, as images are).
class PixelFrame {
 public:
  PixelFrame(const sim::Aabb& bounds, const TopDownOptions& options);
  cv::Point2d ToPixel(const sim::Vec2& p) const;
  // Fixed-point point for OpenCV drawing with 'kShift' fractional bits (sub-pixel accuracy).
  cv::Point ToFixed(const sim::Vec2& p) const;
  static constexpr int kShift = 4;
  double pixels_per_m() const { return pixels_per_m_; }
  cv::Size size() const { return size_; }

 private:
  sim::Aabb bounds_;
  double pixels_per_m_;
  int margin_px_;
  cv::Size size_;
};

// A robot to draw: its base_link pose and preset.
struct RobotOverlay {
  base::Pose2 base_pose;
  const sim::RobotSpec* robot = nullptr;
};

// Returns a BGR picture of 'world' with optional robot and scan (rays drawn from the scan's
// sensor pose 'scan_origin').
cv::Mat RenderTopDown(const sim::WorldSpec& world, const sim::WorldGeometry& geometry,
                      const std::optional<RobotOverlay>& robot, const base::LaserScan* scan,
                      const base::Pose2& scan_origin, const TopDownOptions& options = {});

// Draws a scale bar of a round length (1, 2 or 5 x 10^k m) in the lower-left corner.
void DrawScaleBar(cv::Mat& image, const PixelFrame& frame);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_TOP_DOWN_H_
