// The report-ready pictures of a mapping run: a map, a map compared with the truth, and the
// paths over the truth, each scaled up to a readable size with a title, a legend and a 1 m
// scale bar (README "odolab map").
#ifndef ODOLAB_TOOLS_RENDER_MAP_FIGURES_H_
#define ODOLAB_TOOLS_RENDER_MAP_FIGURES_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mapper/base/occupancy_values.h"
#include "mapper/map_metrics.h"

namespace odolab::tools {

// The map in the lab's colours (occupied black, free white, unknown grey), a pixel per cell,
// row 0 at the top: the map.png of the commands.
cv::Mat MapImage(const base::OccupancyValues& map);

// The whole-number factor that draws 'map' about 900 px wide (at least 1).
int FigureScale(const base::OccupancyValues& map);

// The map in the lab's colours (occupied black, free white, unknown grey), scaled, titled, with
// its legend and scale bar.
cv::Mat MapFigure(const base::OccupancyValues& map, const std::string& title);

// Agreement of 'estimate' with 'truth' cell by cell (the classes of the metrics): occupied in
// both, missed wall (a surface the LiDAR could have seen, 'observable', left unoccupied), false
// occupied, free, unknown, and outside the world; titled, with legend and scale bar.
cv::Mat CompareFigure(const base::OccupancyValues& estimate, const base::OccupancyValues& truth,
                      const std::vector<std::uint8_t>& observable, const std::string& title);

// A path to draw over the truth, with its legend name and colour (BGR).
struct LabelledPath {
  std::string name;
  const std::vector<mapper::StampedPose>* path;
  cv::Scalar colour;
};

// The true path (wide, light, underneath) and each of 'paths' (narrow, on top, in order: where
// they coincide the true path still shows) over the truth, with start (circle) and end (square)
// markers.
cv::Mat TrajectoryFigure(const base::OccupancyValues& truth,
                         const std::vector<mapper::StampedPose>& truth_path,
                         const std::vector<LabelledPath>& paths, const std::string& title);

// The figures in a grid of 'columns' (left to right, then down) on white; one figure as it is.
cv::Mat TileFigures(const std::vector<cv::Mat>& figures, int columns);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_MAP_FIGURES_H_
