#include "tools/render/map_video.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <vector>

#include "mapper/base/map_io.h"

namespace odolab::tools {

struct MapVideo::Writer {
  cv::VideoWriter video;
  cv::Size frame_size;
};

MapVideo::MapVideo(std::string path, int width, int height)
    : path_(std::move(path)),
      temporary_(path_ + ".partial.mp4"),
      scale_(std::max(1, 800 / std::max(width, 1))),
      writer_(std::make_unique<Writer>()) {
  writer_->frame_size = cv::Size(width * scale_, height * scale_);
  writer_->video.open(temporary_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 10.0,
                      writer_->frame_size);
  if (!writer_->video.isOpened()) {
    throw std::runtime_error("cannot open a video writer for '" + path_ + "'");
  }
}

MapVideo::~MapVideo() {
  if (finished_) return;
  writer_->video.release();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void MapVideo::AddFrame(const base::OccupancyValues& map) {
  std::vector<std::uint8_t> pixels = base::MapPicture(map);
  cv::Mat grey(map.height, map.width, CV_8UC1, pixels.data()), big, colour;
  cv::resize(grey, big, writer_->frame_size, 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(big, colour, cv::COLOR_GRAY2BGR);
  writer_->video.write(colour);
}

void MapVideo::Finish() {
  writer_->video.release();
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename the video to '" + path_ + "'");
  finished_ = true;
}

}  // namespace odolab::tools
