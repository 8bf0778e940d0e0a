#include "tools/ros/bag_map.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "mapper/base/input_error.h"
#include "tools/ros/bag_file.h"

namespace odolab::tools {
namespace {

// nav_msgs/MapMetaData's resolution is a float32: 0.05 arrives as 0.0500000007. The decimal
// the sender meant is the float's shortest round-trip text ("0.05", as map_saver's YAML and
// rostopic echo show it); the grid is scored at that, as its saved files would be.
double IntendedResolution(double float32_resolution) {
  char text[32];
  const auto [end, error] =
      std::to_chars(text, text + sizeof text - 1, static_cast<float>(float32_resolution));
  if (error != std::errc()) return float32_resolution;
  *end = '\0';
  return std::strtod(text, nullptr);
}

}  // namespace

base::OccupancyValues ReadBagMap(const std::string& path, const std::string& topic) {
  ros1::GridReading grid;
  try {
    grid = ros1::ReadLastGrid(path, topic);
  } catch (const ros1::BagInputError& e) {
    throw base::InputError(path, 0, "", e.detail());
  }
  const auto bad = [&](const std::string& why) { return base::InputError(path, 0, topic, why); };
  if (!(grid.resolution > 0.0 && std::isfinite(grid.resolution))) {
    throw bad("the grid's resolution " + std::to_string(grid.resolution) + " is not positive");
  }
  if (grid.width <= 0 || grid.height <= 0 ||
      grid.data.size() != static_cast<std::size_t>(grid.width) * grid.height) {
    throw bad("the grid has " + std::to_string(grid.data.size()) + " cells, not width x height (" +
              std::to_string(grid.width) + " x " + std::to_string(grid.height) + ")");
  }
  for (const std::int8_t v : grid.data) {
    if (v < -1 || v > 100) throw bad("a cell value " + std::to_string(v) + " is outside -1..100");
  }
  if (!std::isfinite(grid.origin.x) || !std::isfinite(grid.origin.y)) {
    throw bad("the grid's origin is not finite");
  }
  base::OccupancyValues map;
  map.width = grid.width;
  map.height = grid.height;
  map.resolution_m = IntendedResolution(grid.resolution);
  map.origin = {grid.origin.x, grid.origin.y, grid.origin.yaw};
  map.data = std::move(grid.data);
  return map;
}

}  // namespace odolab::tools
