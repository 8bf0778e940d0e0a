// `odolab render`: a picture of a world: top-down (OpenCV), 3D (OSMesa) or the ground-truth
// raster, with the robot and optionally one scan.
#ifndef ODOLAB_TOOLS_CLI_RENDER_COMMAND_H_
#define ODOLAB_TOOLS_CLI_RENDER_COMMAND_H_

#include <cstdint>
#include <ostream>
#include <string>

#include "tools/lab/cancel.h"

namespace odolab::tools {

struct RenderCommandOptions {
  std::string world;
  std::string robot = "waffle_pi";
  std::string out;
  std::string pose;
  bool scan = false;
  std::uint64_t seed = 1;
  double pixels_per_m = 100.0;
  double truth_resolution = 0.0;
  bool three_d = false;
  const CancelToken* cancel = nullptr;  // checked before the picture is committed
};

// Writes the picture to flags.out (with --truth, its map_server .pgm and .yaml beside it; all
// or none) and says so on 'log'. Throws base::InputError on bad input, before any work.
void RunRenderCommand(const RenderCommandOptions& flags, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_RENDER_COMMAND_H_
