#include "tools/render/map_figures.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "mapper/base/map_io.h"

namespace odolab::tools {
namespace {

constexpr int kTitleH = 36;   // the title band above the map
constexpr int kFooterH = 44;  // the legend and scale bar below it
const cv::Scalar kInk(30, 30, 30);

// A white canvas for a w x h map area: title above, footer below.
cv::Mat Canvas(int w, int h, const std::string& title) {
  cv::Mat image(h + kTitleH + kFooterH, std::max(w, 560), CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(image, title, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.62, kInk, 1, cv::LINE_AA);
  return image;
}

cv::Point ToPixel(const base::OccupancyValues& map, double x, double y, int scale) {
  const double gx = (x - map.origin.x_m) / map.resolution_m;
  const double gy = (y - map.origin.y_m) / map.resolution_m;
  return {static_cast<int>(std::lround(gx * scale)),
          kTitleH + static_cast<int>(std::lround((map.height - gy) * scale))};
}

// Draws the legend's swatches left to right in the footer; returns the x where it ends.
int Legend(cv::Mat& image, const std::vector<std::pair<cv::Scalar, std::string>>& entries) {
  const int y = image.rows - kFooterH + 28;
  int x = 10;
  for (const auto& [colour, text] : entries) {
    cv::rectangle(image, {x, y - 12}, {x + 14, y + 2}, colour, cv::FILLED);
    cv::rectangle(image, {x, y - 12}, {x + 14, y + 2}, cv::Scalar(80, 80, 80), 1);
    cv::putText(image, text, {x + 20, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
    int baseline = 0;
    const int width = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width;
    x += 30 + std::max(width, 8 * static_cast<int>(text.size()));
  }
  return x;
}

void ScaleBar(cv::Mat& image, double pixels_per_m) {
  const int y = image.rows - kFooterH + 26;
  const int length = static_cast<int>(std::lround(pixels_per_m));
  cv::rectangle(image, {image.cols - length - 15, y - 1}, {image.cols - 16, y + 1}, kInk,
                cv::FILLED);  // exactly 'length' pixels: 1 m
  cv::putText(image, "1 m", {image.cols - length / 2 - 28, y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              kInk, 1, cv::LINE_AA);
}

// Pastes the grey map, scaled, into the map area.
void PasteGrey(cv::Mat& image, const base::OccupancyValues& map, int s) {
  cv::Mat grey;
  cv::resize(MapImage(map), grey, {map.width * s, map.height * s}, 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(grey, image(cv::Rect(0, kTitleH, grey.cols, grey.rows)), cv::COLOR_GRAY2BGR);
}

}  // namespace

cv::Mat MapImage(const base::OccupancyValues& map) {
  std::vector<std::uint8_t> pixels = base::MapPicture(map);
  return cv::Mat(map.height, map.width, CV_8UC1, pixels.data()).clone();
}

int FigureScale(const base::OccupancyValues& map) {
  return std::max(1, 900 / std::max(map.width, 1));
}

cv::Mat MapFigure(const base::OccupancyValues& map, const std::string& title) {
  const int s = FigureScale(map);
  cv::Mat image = Canvas(map.width * s, map.height * s, title);
  PasteGrey(image, map, s);
  Legend(image, {{cv::Scalar(0, 0, 0), "occupied"},
                 {cv::Scalar(255, 255, 255), "free"},
                 {cv::Scalar(205, 205, 205), "unknown"}});
  ScaleBar(image, s / map.resolution_m);
  return image;
}

cv::Mat CompareFigure(const base::OccupancyValues& estimate, const base::OccupancyValues& truth,
                      const std::vector<std::uint8_t>& observable, const std::string& title) {
  const cv::Scalar both(0, 0, 0), missed(40, 40, 220), extra(220, 120, 30), free(255, 255, 255),
      unknown(200, 200, 200), outside(150, 150, 150);
  const int s = FigureScale(truth);
  cv::Mat image = Canvas(truth.width * s, truth.height * s, title);
  const auto occupied = base::IsOccupied;
  const auto is_free = base::IsFree;
  for (int iy = 0; iy < truth.height; ++iy) {
    for (int ix = 0; ix < truth.width; ++ix) {
      const std::int8_t t = truth.at(ix, iy), e = estimate.at(ix, iy);
      bool surface = false;
      for (int dy = -1; dy <= 1 && occupied(t) && !surface; ++dy) {
        for (int dx = -1; dx <= 1 && !surface; ++dx) {
          const int nx = ix + dx, ny = iy + dy;
          surface = nx >= 0 && ny >= 0 && nx < truth.width && ny < truth.height &&
                    is_free(truth.at(nx, ny));
        }
      }
      cv::Scalar colour = t < 0 ? outside : unknown;
      if (occupied(e)) {
        colour = occupied(t) ? both : extra;
      } else if (surface && observable[static_cast<std::size_t>(iy) * truth.width + ix]) {
        colour = missed;
      } else if (is_free(e)) {
        colour = free;
      }
      const int row = kTitleH + (truth.height - 1 - iy) * s;
      cv::rectangle(image, {ix * s, row}, {ix * s + s - 1, row + s - 1}, colour, cv::FILLED);
    }
  }
  Legend(image, {{both, "occupied in both"},
                 {missed, "missed wall"},
                 {extra, "false occupied"},
                 {free, "free"},
                 {unknown, "unknown"},
                 {outside, "outside"}});
  ScaleBar(image, s / truth.resolution_m);
  return image;
}

cv::Mat TrajectoryFigure(const base::OccupancyValues& truth,
                         const std::vector<mapper::StampedPose>& truth_path,
                         const std::vector<LabelledPath>& paths, const std::string& title) {
  const int s = FigureScale(truth);
  cv::Mat image = Canvas(truth.width * s, truth.height * s, title);
  PasteGrey(image, truth, s);
  const cv::Scalar true_colour(120, 200, 100);
  const auto draw = [&](const std::vector<mapper::StampedPose>& path, const cv::Scalar& colour,
                        int thickness) {
    for (std::size_t i = 1; i < path.size(); ++i) {
      cv::line(image, ToPixel(truth, path[i - 1].pose.x_m, path[i - 1].pose.y_m, s),
               ToPixel(truth, path[i].pose.x_m, path[i].pose.y_m, s), colour, thickness,
               cv::LINE_AA);
    }
  };
  draw(truth_path, true_colour, 7);
  for (const LabelledPath& p : paths) draw(*p.path, p.colour, 2);
  const auto ends = [&](const std::vector<mapper::StampedPose>& path, const cv::Scalar& colour) {
    if (path.empty()) return;
    const cv::Point start = ToPixel(truth, path.front().pose.x_m, path.front().pose.y_m, s);
    const cv::Point end = ToPixel(truth, path.back().pose.x_m, path.back().pose.y_m, s);
    cv::circle(image, start, 7, colour, 2, cv::LINE_AA);
    cv::rectangle(image, end - cv::Point(6, 6), end + cv::Point(6, 6), colour, 2);
  };
  ends(truth_path, cv::Scalar(40, 130, 30));
  for (const LabelledPath& p : paths) ends(*p.path, p.colour);
  std::vector<std::pair<cv::Scalar, std::string>> legend = {{true_colour, "true path"}};
  for (const LabelledPath& p : paths) legend.emplace_back(p.colour, p.name);
  const int legend_end = Legend(image, legend);
  cv::putText(image, "o start   [] end", {std::max(300, legend_end), image.rows - kFooterH + 28},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
  ScaleBar(image, s / truth.resolution_m);
  return image;
}

cv::Mat TileFigures(const std::vector<cv::Mat>& figures, int columns) {
  if (figures.size() == 1) return figures.front();
  if (figures.empty() || columns < 1) return cv::Mat(1, 1, CV_8UC3, cv::Scalar(255, 255, 255));
  const int cols = std::min(columns, static_cast<int>(figures.size()));
  const int rows = (static_cast<int>(figures.size()) + cols - 1) / cols;
  int w = 0, h = 0;
  for (const cv::Mat& f : figures) {
    w = std::max(w, f.cols);
    h = std::max(h, f.rows);
  }
  cv::Mat grid(rows * h, cols * w, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    figures[i].copyTo(grid(cv::Rect(c * w, r * h, figures[i].cols, figures[i].rows)));
  }
  return grid;
}

}  // namespace odolab::tools
