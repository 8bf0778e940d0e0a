// OccupancyValues: a grid of nav_msgs/OccupancyGrid values, -1 unknown and 0..100 occupancy.
//
// Grid convention (used everywhere in odolab): cell (ix, iy) has ix along +x and iy along +y;
// 'origin' is the world pose of the lower-left corner of cell (0, 0) (yaw is carried but, as in
// ROS, ignored by most consumers); data is row-major from (0, 0), so cell (ix, iy) is at
// data[iy * width + ix]. Images are flipped on export so that row 0 is the top (max y).
#ifndef ODOLAB_MAPPER_BASE_OCCUPANCY_VALUES_H_
#define ODOLAB_MAPPER_BASE_OCCUPANCY_VALUES_H_

#include <cstdint>
#include <vector>

#include "mapper/base/messages.h"

namespace odolab::base {

struct OccupancyValues {
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Pose2 origin;
  std::vector<std::int8_t> data;

  std::int8_t at(int ix, int iy) const { return data[static_cast<std::size_t>(iy) * width + ix]; }
};

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_OCCUPANCY_VALUES_H_
