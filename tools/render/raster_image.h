// The ground-truth raster as a picture, in the lab's colours: occupied black, free white,
// outside grey; row 0 is the top (max y), as map_server images are.
#ifndef ODOLAB_TOOLS_RENDER_RASTER_IMAGE_H_
#define ODOLAB_TOOLS_RENDER_RASTER_IMAGE_H_

#include <opencv2/core.hpp>

#include "sim/ground_truth_raster.h"

namespace odolab::tools {

// Returns an 8-bit single-channel image, one pixel per cell: 0 occupied, 254 free, 205 outside.
cv::Mat RasterImage(const sim::GroundTruthRaster& raster);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_RASTER_IMAGE_H_
