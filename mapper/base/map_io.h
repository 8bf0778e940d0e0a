// ROS map_server files: a YAML description plus a PGM/PNG image (see README "File formats").
#ifndef ODOLAB_MAPPER_BASE_MAP_IO_H_
#define ODOLAB_MAPPER_BASE_MAP_IO_H_

#include <cstdint>
#include <string>
#include <vector>

#include "mapper/base/occupancy_values.h"

namespace odolab::base {

// Returns the map described by the map_server YAML at 'yaml_path' (keys image, resolution, origin,
// occupied_thresh, free_thresh, negate, optional mode trinary|scale|raw), with pixels converted as
// map_server does (occ = (255 - mean)/255, or the shade when negated; rows flipped so cell (0, 0)
// is the lower-left pixel). Throws InputError naming the file, line and key on bad input.
OccupancyValues ReadMapServer(const std::string& yaml_path);

// Returns the trinary map_server PGM (P5) of 'map', rows flipped so row 0 is the top: unknown
// (-1) and undecided values 205, free (value <= 20) 254, occupied (value >= 65) 0, as nav2's
// map saver; with the YAML below the file reloads to the same three classes.
std::string EncodeMapServerPgm(const OccupancyValues& map);

// Returns the map_server YAML describing 'map' stored in 'image_file' (trinary mode, negate 0,
// occupied_thresh 0.65, free_thresh 0.196: the thresholds with which unknown reloads as unknown).
std::string MapServerYaml(const OccupancyValues& map, const std::string& image_file);

// Returns an 8-bit grey picture in the lab's colours, row 0 at the top: the PGM's three classes
// with free pure white (255), occupied black, unknown and undecided grey (205). Encode it as PNG.
std::vector<std::uint8_t> MapPicture(const OccupancyValues& map);

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_MAP_IO_H_
