// ROS map_server files: a YAML description plus a PGM/PNG image (see README "File formats").
#ifndef ODOLAB_MAPPER_MAP_IO_H_
#define ODOLAB_MAPPER_MAP_IO_H_

#include <string>

#include "mapper/occupancy_values.h"

namespace odolab::mapper {

// Returns the map described by the map_server YAML at 'yaml_path' (keys image, resolution, origin,
// occupied_thresh, free_thresh, negate, optional mode trinary|scale|raw), with pixels converted as
// map_server does (occ = (255 - mean)/255, or the shade when negated; rows flipped so cell (0, 0)
// is the lower-left pixel). Throws InputError naming the file, line and key on bad input.
OccupancyValues ReadMapServer(const std::string& yaml_path);

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_MAP_IO_H_
