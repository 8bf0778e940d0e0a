// Occupied pixels of a map image merged into few axis-aligned rectangles.
#ifndef ODOLAB_SIM_MAP_IMAGE_H_
#define ODOLAB_SIM_MAP_IMAGE_H_

#include <vector>

#include "mapper/base/occupancy_values.h"
#include "sim/geometry.h"

namespace odolab::sim {

// Returns rectangles (world frame) that exactly tile the occupied cells (value > 50 after
// map_server's thresholds, i.e. 100) of 'map': horizontal runs of each row, each merged with the
// run of identical extent directly below it. The map's origin yaw rotates nothing (as in ROS).
std::vector<Aabb> MergeOccupiedCells(const base::OccupancyValues& map);

}  // namespace odolab::sim

#endif  // ODOLAB_SIM_MAP_IMAGE_H_
