#include "tools/render/map_video.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <vector>

#include "mapper/base/map_io.h"
#include "mapper/base/silenced_stderr.h"

namespace odolab::tools {

struct MapVideo::Writer {
  cv::VideoWriter video;
  cv::Size frame_size;
};

MapVideo::MapVideo(std::string path, int width, int height)
    : path_(std::move(path)),
      scale_(std::max(1, 800 / std::max(width, 1))),
      writer_(std::make_unique<Writer>()) {
  writer_->frame_size = cv::Size(width * scale_, height * scale_);
  writer_->video.open(path_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 10.0,
                      writer_->frame_size);
  if (!writer_->video.isOpened()) {
    throw std::runtime_error("cannot open a video writer for '" + path_ + "'");
  }
}

MapVideo::~MapVideo() { writer_->video.release(); }

void MapVideo::AddFrame(const base::OccupancyValues& map) {
  std::vector<std::uint8_t> pixels = base::MapPicture(map);
  cv::Mat grey(map.height, map.width, CV_8UC1, pixels.data()), big, colour;
  cv::resize(grey, big, writer_->frame_size, 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(big, colour, cv::COLOR_GRAY2BGR);
  writer_->video.write(colour);
  ++frames_;
}

void MapVideo::Finish(const std::string& label) {
  writer_->video.release();
  if (frames_ == 0) return;  // a run without scans: nothing a player could check
  // OpenCV's writer reports no write error: read the file back, as a player would.
  cv::VideoCapture check;
  {
    const base::SilencedStderr quiet;  // FFmpeg's own "moov atom not found"
    check.open(path_, cv::CAP_FFMPEG);
  }
  const double frames = check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : -1.0;
  if (!check.isOpened() || static_cast<int>(frames) != frames_) {
    throw std::runtime_error(
        "cannot write '" + label + "': the video written does not play back (" +
        (check.isOpened() ? std::to_string(static_cast<int>(frames)) + " of " +
                                std::to_string(frames_) + " frames"
                          : std::string("no playable MP4; is the disk full?")) +
        ")");
  }
}

}  // namespace odolab::tools
