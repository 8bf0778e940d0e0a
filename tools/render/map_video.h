// MapVideo: an MP4 of a map growing, one frame per call (OpenCV VideoWriter, MPEG-4 part 2 at 10
// frames/s), each frame the map's picture scaled up by a whole factor to about 800 pixels wide.
// The writer's silent failures (a full disk leaves an MP4 without its `moov` atom) are caught
// by Finish(), which reads the file back and counts its frames. Where the file lands (a
// temporary, committed with the run's other outputs) is the caller's: tools/cli/output_set.h.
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
  // Closes the file and checks that it plays back with every frame. Throws std::runtime_error
  // naming 'label' (the file as the user knows it) if not.
  void Finish(const std::string& label);

 private:
  struct Writer;
  std::string path_;
  int scale_ = 1;
  int frames_ = 0;
  std::unique_ptr<Writer> writer_;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_MAP_VIDEO_H_
