// Tests for the report-ready pictures: tools/render/map_figures.h and the sweep plot's ticks.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/render/map_figures.h"
#include "tools/render/sweep_plot.h"

namespace odolab::tools {
namespace {

base::OccupancyValues Room() {
  base::OccupancyValues map;
  map.width = 60;
  map.height = 40;
  map.resolution_m = 0.05;
  map.data.assign(60 * 40, 0);
  for (int x = 0; x < 60; ++x) map.data[x] = map.data[39 * 60 + x] = 100;
  for (int y = 0; y < 40; ++y) map.data[y * 60] = map.data[y * 60 + 59] = 100;
  for (int i = 0; i < 200; ++i) map.data[20 * 60 + 5 + i % 50] = -1;
  return map;
}

int Count(const cv::Mat& image, const cv::Vec3b& colour) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) n += image.at<cv::Vec3b>(y, x) == colour;
  }
  return n;
}

// A 3 m x 2 m map is drawn at a readable size (15 px per cell), with a title band above and a
// legend and scale bar below: a 1 m bar is 20 cells long.
TEST(MapFiguresTest, AMapFigureIsScaledAndFramed) {
  const base::OccupancyValues map = Room();
  EXPECT_EQ(FigureScale(map), 15);
  const cv::Mat f = MapFigure(map, "a room");
  EXPECT_EQ(f.cols, 900);
  EXPECT_GT(f.rows, 40 * 15);
  // The title band has ink; the map area starts below it.
  cv::Mat band = f(cv::Rect(0, 0, f.cols, 30));
  EXPECT_GT(band.cols * band.rows - Count(band, {255, 255, 255}), 50);
  // The scale bar: a dark 300 px line (1 m at 15 px per 5 cm cell) in the footer.
  int longest = 0;
  for (int y = f.rows - 44; y < f.rows; ++y) {
    int run = 0;
    for (int x = 0; x < f.cols; ++x) {
      run = f.at<cv::Vec3b>(y, x) == cv::Vec3b(30, 30, 30) ? run + 1 : 0;
      longest = std::max(longest, run);
    }
  }
  EXPECT_EQ(longest, 300);
}

// The comparison's legend names every colour it uses, the outside grey included.
TEST(MapFiguresTest, TheComparisonLegendShowsOutside) {
  base::OccupancyValues truth = Room();
  for (int i = 0; i < 60 * 3; ++i) truth.data[i] = -1;  // outside the world: the bottom rows
  const std::vector<std::uint8_t> observable(truth.data.size(), 1);
  const cv::Mat f = CompareFigure(Room(), truth, observable, "room");
  const cv::Mat footer = f(cv::Rect(0, f.rows - 44, f.cols, 44));
  EXPECT_GT(Count(footer, {150, 150, 150}), 50);  // the "outside" swatch
}

// Where the odometry lies on the true path, the true path still shows around it.
TEST(MapFiguresTest, TheTruePathShowsUnderACoincidentOdometryPath) {
  const base::OccupancyValues truth = Room();
  std::vector<mapper::StampedPose> path;
  for (int i = 0; i <= 100; ++i) path.push_back({i * 0.1, {0.5 + 0.02 * i, 1.0, 0.0}});
  const cv::Mat f = TrajectoryFigure(truth, path, {{"odometry", &path, {40, 40, 220}}}, "same");
  EXPECT_GT(Count(f, {120, 200, 100}), 2 * 600);  // 2 m of 7 px line, 2 px covered
  EXPECT_GT(Count(f, {40, 40, 220}), 600);
}

// Ticks sit on round values (1, 2 or 5 x 10^k), about five over the range.
TEST(SweepPlotTest, TicksAreRound) {
  for (const auto& [lo, hi] : {std::pair{-0.531, 0.0393}, std::pair{-2.3, 7.9},
                               std::pair{0.9831, 0.9852}, std::pair{-120.0, -3.0}}) {
    const std::vector<double> ticks = SweepTicks(lo, hi);
    ASSERT_GE(ticks.size(), 3u) << lo << " " << hi;
    EXPECT_LE(ticks.size(), 11u);
    const double step = ticks[1] - ticks[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                std::abs(mantissa - 5) < 1e-6)
        << step;
    for (const double t : ticks) {
      EXPECT_NEAR(t / step, std::round(t / step), 1e-6);
      EXPECT_GE(t, lo - 1e-12);
      EXPECT_LE(t, hi + 1e-12);
    }
  }
}

}  // namespace
}  // namespace odolab::tools
