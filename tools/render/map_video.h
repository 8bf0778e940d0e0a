// MapVideo: an MP4 of a map growing, one frame per call (OpenCV VideoWriter, MPEG-4 part 2 at 10
// frames/s), each frame the map's picture scaled up by a whole factor to about 800 pixels wide.
// It is written under a temporary name and renamed into place by Finish(); destroyed
// unfinished (an error, an interrupted run) it removes the temporary and leaves 'path' as it was.
#ifndef ODOLAB_TOOLS_RENDER_MAP_VIDEO_H_
#define ODOLAB_TOOLS_RENDER_MAP_VIDEO_H_

#include <memory>
#include <string>

#include "mapper/base/occupancy_values.h"

namespace odolab::tools {

class MapVideo {
 public:
  // Opens the video for maps of 'width' x 'height' cells. Throws std::runtime_error if OpenCV
  // cannot write it.
  MapVideo(std::string path, int width, int height);
  ~MapVideo();
  MapVideo(const MapVideo&) = delete;
  MapVideo& operator=(const MapVideo&) = delete;

  // Appends the picture of 'map' (of the size given at construction).
  void AddFrame(const base::OccupancyValues& map);
  // Closes the file and renames it into place. Throws std::runtime_error on failure.
  void Finish();

 private:
  struct Writer;
  std::string path_;
  std::string temporary_;
  int scale_ = 1;
  std::unique_ptr<Writer> writer_;
  bool finished_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_MAP_VIDEO_H_
