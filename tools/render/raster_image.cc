#include "tools/render/raster_image.h"

namespace odolab::tools {

cv::Mat RasterImage(const sim::GroundTruthRaster& raster) {
  cv::Mat image(raster.height, raster.width, CV_8UC1);
  for (int iy = 0; iy < raster.height; ++iy) {
    std::uint8_t* row = image.ptr<std::uint8_t>(raster.height - 1 - iy);
    for (int ix = 0; ix < raster.width; ++ix) {
      switch (raster.at(ix, iy)) {
        case sim::TruthCell::kOccupied:
          row[ix] = 0;
          break;
        case sim::TruthCell::kFree:
          row[ix] = 254;
          break;
        case sim::TruthCell::kOutside:
          row[ix] = 205;
          break;
      }
    }
  }
  return image;
}

}  // namespace odolab::tools
