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

// map_server's trinary classes (occupied_thresh 0.65, free_thresh 0.196) on the 0..100 scale,
// as nav2's map saver applies them: a value >= rint(100 occupied_thresh) = 65 is occupied, one
// <= rint(100 free_thresh) = 20 is free, anything else (-1 included) unknown. Map files, the
// metrics, the pictures and the replay summary all classify cells with these.
inline constexpr double kOccupiedThresh = 0.65;
inline constexpr double kFreeThresh = 0.196;
inline constexpr std::int8_t kOccupiedAtLeast = 65;
inline constexpr std::int8_t kFreeAtMost = 20;

// Returns true if the 0..100 value 'v' is occupied (false for -1, unknown).
constexpr bool IsOccupied(std::int8_t v) { return v >= kOccupiedAtLeast && v <= 100; }
// Returns true if the 0..100 value 'v' is free (false for -1, unknown).
constexpr bool IsFree(std::int8_t v) { return v >= 0 && v <= kFreeAtMost; }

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
