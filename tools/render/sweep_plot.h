// The plot of a sweep: the bias (estimate - truth, with its 95 % interval) against the first
// axis, one series per value of the other axes, the analytic prediction as a cross.
#ifndef ODOLAB_TOOLS_RENDER_SWEEP_PLOT_H_
#define ODOLAB_TOOLS_RENDER_SWEEP_PLOT_H_

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "tools/lab/sweep.h"

namespace odolab::tools {

// Returns the 900 x 600 picture.
cv::Mat RenderSweepPlot(const std::string& title, const std::vector<SweepAxis>& axes,
                        const std::vector<std::vector<std::string>>& points,
                        const std::vector<PointSummary>& summaries);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_RENDER_SWEEP_PLOT_H_
