// A map from a ROS 1 bag: the last nav_msgs/OccupancyGrid on a topic, as `rosbag record /map`
// keeps a mapping node's /map, for `odolab score --map run.bag` (map_server's map_saver is not
// in Debian 12).
#ifndef ODOLAB_TOOLS_ROS_BAG_MAP_H_
#define ODOLAB_TOOLS_ROS_BAG_MAP_H_

#include <string>

#include "mapper/base/occupancy_values.h"

namespace odolab::tools {

// Returns the last grid on 'topic' of the bag 'path'. Throws base::InputError naming the bag and
// the topic when it is not a bag, has no such topic, or the grid is malformed (a data length
// other than width x height, values outside -1..100, a resolution that is not positive).
base::OccupancyValues ReadBagMap(const std::string& path, const std::string& topic);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_ROS_BAG_MAP_H_
