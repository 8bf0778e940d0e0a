#include "tools/lab/sweep.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

#include "mapper/base/input_error.h"
#include "tools/lab/calibration/trials.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

SweepAxis ParseSweepAxis(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw base::InputError("--vary", 0, "", "expected KEY=V1,V2,..., got '" + text + "'");
  }
  SweepAxis axis;
  axis.key = text.substr(0, equals);
  std::stringstream values(text.substr(equals + 1));
  for (std::string v; std::getline(values, v, ',');) {
    if (v.empty()) throw base::InputError("--vary", 0, axis.key, "empty value in '" + text + "'");
    axis.values.push_back(v);
  }
  ParseOverride(axis.key + "=" + axis.values.front());  // rejects unknown keys now
  return axis;
}

std::int64_t GridPointCount(const std::vector<SweepAxis>& axes) {
  std::int64_t count = 1;
  for (const SweepAxis& axis : axes) {
    const auto size = static_cast<std::int64_t>(axis.values.size());
    count = (size == 0 || count <= std::numeric_limits<std::int64_t>::max() / size)
                ? count * size
                : std::numeric_limits<std::int64_t>::max();
  }
  return count;
}

void CheckSweepSize(const std::vector<SweepAxis>& axes, std::int64_t trials, std::int64_t shards) {
  const std::int64_t points = GridPointCount(axes);
  if (points > kMaxSweepPoints) {
    throw base::InputError("--vary", 0, "",
                           std::to_string(points) + " grid points; a sweep has at most " +
                               std::to_string(kMaxSweepPoints));
  }
  if (trials < 1) throw base::InputError("--trials", 0, "", "must be at least 1");
  if (trials > kMaxSweepTrials / points) {
    throw base::InputError("--trials", 0, "",
                           std::to_string(points) + " grid points x " + std::to_string(trials) +
                               " trials = " + std::to_string(points * trials) +
                               " trials; a sweep runs at most " + std::to_string(kMaxSweepTrials) +
                               " in all");
  }
  if (shards > points * trials) {
    throw base::InputError("--shard", 0, "",
                           std::to_string(shards) + " shards for " +
                               std::to_string(points * trials) +
                               " trials; at most one shard per trial");
  }
}

std::vector<std::vector<std::string>> GridPoints(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<std::string>> points{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& p : points) {
      for (const std::string& v : axis.values) {
        next.push_back(p);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<SweepRow> RunSweepItems(const Experiment& experiment,
                                    const std::vector<std::shared_ptr<const sim::Model>>& models,
                                    const std::vector<std::uint64_t>& seeds,
                                    const std::vector<int>& items, int trials_per_point, int jobs,
                                    const std::function<void(int, int)>& on_done,
                                    const CancelToken* cancel) {
  std::mutex done_mutex;
  int done = 0;
  const int total = static_cast<int>(items.size());
  return RunTrials<SweepRow>(
      total, jobs,
      [&](int i) {
        const int w = items[i];
        SweepRow row;
        row.point = w / trials_per_point;
        row.trial = w % trials_per_point;
        const std::uint64_t point_seed = TrialSeed(seeds[row.point], row.point);
        const TrialOutcome t =
            experiment.run_trial(models[row.point], point_seed, row.trial, cancel);
        row.estimate = t.estimate;
        row.truth = t.truth;
        row.prediction = t.prediction;
        row.quantization_bound = t.quantization_bound;
        row.secondary = t.secondary;
        row.incident = t.incident;
        if (on_done) {
          std::lock_guard<std::mutex> lock(done_mutex);
          on_done(++done, total);
        }
        return row;
      },
      cancel);
}

std::vector<PointSummary> SummarizePoints(const std::vector<SweepRow>& rows, int point_count) {
  std::vector<std::vector<double>> estimates(point_count);
  std::vector<PointSummary> out(point_count);
  for (const SweepRow& r : rows) {
    if (r.incident.empty()) {
      estimates[r.point].push_back(r.estimate);
    } else {
      ++out[r.point].failed;
    }
    out[r.point].truth = r.truth;
    out[r.point].prediction = r.prediction;
    out[r.point].quantization_bound = r.quantization_bound;
  }
  for (int p = 0; p < point_count; ++p) {
    out[p].estimate = Summarize(estimates[p]);
    if (estimates[p].empty()) {  // no estimate, not an estimate of 0
      Summary& e = out[p].estimate;
      e.mean = e.stddev = e.ci95_lo = e.ci95_hi = NAN;
    }
  }
  return out;
}

}  // namespace odolab::tools
