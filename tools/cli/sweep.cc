#include "tools/cli/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "mapper/base/input_error.h"
#include "sim/model.h"
#include "tools/cli/atomic_file.h"
#include "tools/lab/calibration/experiments.h"
#include "tools/lab/calibration/statistics.h"
#include "tools/lab/calibration/trials.h"
#include "tools/lab/calibration/umbmark.h"

namespace odolab::tools {
namespace {

using base::InputError;

// One trial of one grid point, as a row of trials.csv.
struct Row {
  int point = 0;
  int trial = 0;
  double estimate = 0.0;    // the experiment's estimate (radius, separation, or UMBmark's E_b)
  double truth = 0.0;       // what it estimates
  double prediction = NAN;  // the analytic estimate (NaN where none exists)
  double quantization_bound = NAN;  // the half-width the encoder resolution alone allows
  double secondary = NAN;           // radius: the tape; separation: the half-track; umbmark: E_d
};

std::string Number(double v) {
  if (std::isnan(v)) return "";
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

double ParseNumber(const std::string& text, const std::string& file, int line) {
  if (text.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0') throw InputError(file, line, "", "'" + text + "' is not a number");
  return v;
}

// The grid points: the cartesian product of the axes' values, the first axis varying slowest.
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

nlohmann::json Metadata(const SweepOptions& o) {
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : o.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  nlohmann::json sets = nlohmann::json::array();
  for (const Override& s : o.overrides) sets.push_back(s.key + "=" + s.value);
  return {{"experiment", o.experiment},
          {"world", o.world},
          {"robot", o.robot},
          {"axes", axes},
          {"set", sets},
          {"trials", o.trials},
          {"seed", o.seed},
          {"shards", o.shards}};
}

std::string RowsCsv(const std::vector<Row>& rows, const std::vector<SweepAxis>& axes,
                    const std::vector<std::vector<std::string>>& points) {
  std::string out = "point";
  for (const SweepAxis& a : axes) out.append(",").append(a.key);
  out += ",trial,estimate,truth,prediction,quantization_bound,secondary\n";
  for (const Row& r : rows) {
    out += std::to_string(r.point);
    for (const std::string& v : points[r.point]) out.append(",").append(v);
    // Piece by piece: g++ 12 warns falsely (-Wrestrict) about long operator+ chains.
    for (const std::string& field :
         {std::to_string(r.trial), Number(r.estimate), Number(r.truth), Number(r.prediction),
          Number(r.quantization_bound), Number(r.secondary)}) {
      out.append(",").append(field);
    }
    out.append("\n");
  }
  return out;
}

struct PointSummary {
  Summary estimate;
  double truth = 0.0;
  double prediction = NAN;
  double quantization_bound = NAN;
};

std::vector<PointSummary> Summaries(const std::vector<Row>& rows, int point_count) {
  std::vector<std::vector<double>> estimates(point_count);
  std::vector<PointSummary> out(point_count);
  for (const Row& r : rows) {
    estimates[r.point].push_back(r.estimate);
    out[r.point].truth = r.truth;
    out[r.point].prediction = r.prediction;
    out[r.point].quantization_bound = r.quantization_bound;
  }
  for (int p = 0; p < point_count; ++p) out[p].estimate = Summarize(estimates[p]);
  return out;
}

// A plot of the bias (estimate - truth, with its 95 % interval) against the first axis, one
// series per value of the other axes, the analytic prediction dashed.
cv::Mat Plot(const std::string& title, const std::vector<SweepAxis>& axes,
             const std::vector<std::vector<std::string>>& points,
             const std::vector<PointSummary>& summaries) {
  const int width = 900, height = 600, left = 110, right = 40, top = 110, bottom = 70;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto x_of = [&](int p) {
    char* end = nullptr;
    const double v = std::strtod(points[p][0].c_str(), &end);
    if (*end == '\0') return v;
    const auto& values = axes[0].values;
    return static_cast<double>(std::find(values.begin(), values.end(), points[p][0]) -
                               values.begin());
  };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const PointSummary& s = summaries[p];
    x0 = std::min(x0, x_of(p));
    x1 = std::max(x1, x_of(p));
    for (const double y :
         {s.estimate.ci95_lo - s.truth, s.estimate.ci95_hi - s.truth,
          std::isnan(s.prediction) ? s.estimate.mean - s.truth : s.prediction - s.truth}) {
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  y0 = std::min(y0, 0.0);
  y1 = std::max(y1, 0.0);
  if (x1 <= x0) {
    x0 -= 1.0;
    x1 += 1.0;
  }
  const double x_pad = 0.06 * (x1 - x0);
  x0 -= x_pad;
  x1 += x_pad;
  if (y1 <= y0) {
    y0 -= 1e-6;
    y1 += 1e-6;
  }
  const double pad = 0.08 * (y1 - y0);
  y0 -= pad;
  y1 += pad;
  const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * (width - left - right); };
  const auto py = [&](double y) { return top + (y1 - y) / (y1 - y0) * (height - top - bottom); };
  const cv::Scalar axis(40, 40, 40), grid(225, 225, 225);
  for (int k = 0; k <= 5; ++k) {
    const double y = y0 + k * (y1 - y0) / 5;
    cv::line(image, {left, static_cast<int>(py(y))}, {width - right, static_cast<int>(py(y))},
             grid);
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", y);
    cv::putText(image, label, {8, static_cast<int>(py(y)) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                axis, 1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < axes[0].values.size(); ++i) {
    double x = 0;
    for (std::size_t p = 0; p < points.size(); ++p) {
      if (points[p][0] == axes[0].values[i]) x = x_of(p);
    }
    cv::putText(image, axes[0].values[i], {static_cast<int>(px(x)) - 20, height - bottom + 22},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1, cv::LINE_AA);
  }
  cv::line(image, {left, static_cast<int>(py(0))}, {width - right, static_cast<int>(py(0))}, axis,
           1);
  cv::rectangle(image, {left, top}, {width - right, height - bottom}, axis, 1);
  cv::putText(image, title, {12, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.65, axis, 1, cv::LINE_AA);
  cv::putText(image, axes[0].key, {width / 2 - 60, height - 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55,
              axis, 1, cv::LINE_AA);
  cv::putText(image, "bias (estimate - truth)", {8, top - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis,
              1, cv::LINE_AA);
  // Series: points sharing the values of the other axes.
  const cv::Scalar colours[] = {
      {200, 80, 30}, {40, 40, 200}, {40, 150, 40}, {150, 60, 150}, {30, 150, 200}};
  std::map<std::vector<std::string>, int> series;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const std::vector<std::string> rest(points[p].begin() + 1, points[p].end());
    const int s = series.emplace(rest, static_cast<int>(series.size())).first->second;
    const cv::Scalar colour = colours[s % 5];
    const PointSummary& sum = summaries[p];
    const int x = static_cast<int>(px(x_of(p)));
    cv::line(image, {x, static_cast<int>(py(sum.estimate.ci95_lo - sum.truth))},
             {x, static_cast<int>(py(sum.estimate.ci95_hi - sum.truth))}, colour, 2, cv::LINE_AA);
    cv::circle(image, {x, static_cast<int>(py(sum.estimate.mean - sum.truth))}, 5, colour,
               cv::FILLED, cv::LINE_AA);
    if (!std::isnan(sum.prediction)) {
      cv::drawMarker(image, {x, static_cast<int>(py(sum.prediction - sum.truth))}, colour,
                     cv::MARKER_TILTED_CROSS, 12, 1, cv::LINE_AA);
    }
  }
  cv::putText(image, "dot: mean, bar: 95% CI, x: analytic prediction (no slip)", {12, 52},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1, cv::LINE_AA);
  int legend_x = 12;
  for (const auto& [rest, index] : series) {
    if (rest.empty()) break;
    std::string label;
    for (std::size_t a = 0; a < rest.size(); ++a)
      label.append(axes[a + 1].key).append("=").append(rest[a]).append("  ");
    cv::putText(image, label, {legend_x, 74}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colours[index % 5], 1,
                cv::LINE_AA);
    legend_x += 12 + 8 * static_cast<int>(label.size());
  }
  return image;
}

// Writes trials.csv, sweep.json and (complete runs) the summary files.
void WriteOutputs(const nlohmann::json& meta, const std::vector<SweepAxis>& axes,
                  const std::vector<Row>& rows, bool complete, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path out(out_dir);
  const auto points = GridPoints(axes);
  WriteFileAtomically((out / "trials.csv").string(), RowsCsv(rows, axes, points));
  if (complete) {
    const std::vector<PointSummary> summaries = Summaries(rows, static_cast<int>(points.size()));
    std::string csv = "point";
    std::string md = "|";
    for (const SweepAxis& a : axes) {
      csv.append(",").append(a.key);
      md.append(" ").append(a.key).append(" |");
    }
    csv +=
        ",trials,mean,std,ci95_lo,ci95_hi,truth,bias,relative_bias,predicted_bias,quantization_"
        "bound\n";
    md +=
        " trials | estimate (mean +- std) | 95% CI | truth | bias | relative bias | predicted bias "
        "| quantization bound |\n|";
    for (std::size_t i = 0; i < axes.size() + 8; ++i) md += "---|";
    md += "\n";
    for (std::size_t p = 0; p < points.size(); ++p) {
      const PointSummary& s = summaries[p];
      const double bias = s.estimate.mean - s.truth;
      const double predicted = std::isnan(s.prediction) ? NAN : s.prediction - s.truth;
      csv += std::to_string(p);
      md += "|";
      for (const std::string& v : points[p]) {
        csv.append(",").append(v);
        md.append(" ").append(v).append(" |");
      }
      for (const std::string& field :
           {std::to_string(s.estimate.n), Number(s.estimate.mean), Number(s.estimate.stddev),
            Number(s.estimate.ci95_lo), Number(s.estimate.ci95_hi), Number(s.truth), Number(bias),
            Number(bias / s.truth), Number(predicted), Number(s.quantization_bound)}) {
        csv.append(",").append(field);
      }
      csv.append("\n");
      const auto short_number = [](double v) {
        if (std::isnan(v)) return std::string("-");
        char text[32];
        std::snprintf(text, sizeof text, "%+.3g", v);
        return std::string(text);
      };
      char cells[512];
      std::snprintf(cells, sizeof cells,
                    " %d | %.6g +- %.2g | [%.6g, %.6g] | %.6g | %+.3g | %+.3g %% | %s | %s |\n",
                    s.estimate.n, s.estimate.mean, s.estimate.stddev, s.estimate.ci95_lo,
                    s.estimate.ci95_hi, s.truth, bias, 100 * bias / s.truth,
                    short_number(predicted).c_str(), short_number(s.quantization_bound).c_str());
      md += cells;
    }
    WriteFileAtomically((out / "sweep.csv").string(), csv);
    WriteFileAtomically((out / "sweep.md").string(),
                        "# " + meta["experiment"].get<std::string>() + " sweep\n\n" + md);
    WriteImageAtomically(
        (out / "sweep.png").string(),
        Plot(meta["experiment"].get<std::string>() + " sweep: bias", axes, points, summaries));
  }
  WriteFileAtomically((out / "sweep.json").string(), meta.dump(2) + "\n");
}

}  // namespace

SweepAxis ParseSweepAxis(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw InputError("--vary", 0, "", "expected KEY=V1,V2,..., got '" + text + "'");
  }
  SweepAxis axis;
  axis.key = text.substr(0, equals);
  std::stringstream values(text.substr(equals + 1));
  for (std::string v; std::getline(values, v, ',');) {
    if (v.empty()) throw InputError("--vary", 0, axis.key, "empty value in '" + text + "'");
    axis.values.push_back(v);
  }
  ParseOverride(axis.key + "=" + axis.values.front());  // rejects unknown keys now
  return axis;
}

nlohmann::json RunSweep(const SweepOptions& options, std::ostream& log) {
  if (options.axes.empty()) throw InputError("--vary", 0, "", "at least one --vary is required");
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw InputError("--shard", 0, "", "expected K/N with 0 <= K < N");
  }
  if (options.experiment != "radius" && options.experiment != "separation" &&
      options.experiment != "umbmark") {
    throw InputError("--experiment", 0, "", "must be radius, separation or umbmark");
  }
  const auto points = GridPoints(options.axes);
  // Every grid point's setup, loaded (and checked) before any trial runs.
  std::vector<RunSetup> setups;
  for (const auto& values : points) {
    std::vector<Override> overrides = options.overrides;
    for (std::size_t a = 0; a < values.size(); ++a) {
      overrides.push_back(ParseOverride(options.axes[a].key + "=" + values[a]));
    }
    try {
      setups.push_back(LoadRunSetup(options.world, options.robot, overrides, options.seed));
    } catch (const InputError& e) {
      // A bad grid value is the --vary flag's, not --set's.
      for (std::size_t a = 0; a < values.size(); ++a) {
        if (e.file() == "--set" && e.key() == options.axes[a].key) {
          throw InputError("--vary", 0, e.key(), e.message());
        }
      }
      throw;
    }
  }
  std::vector<int> items;
  const int total = static_cast<int>(points.size()) * options.trials;
  for (int w = options.shard; w < total; w += options.shards) items.push_back(w);
  log << options.experiment << " sweep: " << points.size() << " points x " << options.trials
      << " trials"
      << (options.shards > 1
              ? ", shard " + std::to_string(options.shard) + "/" + std::to_string(options.shards)
              : std::string())
      << ": " << items.size() << " trials\n";

  // One compiled model per grid point, shared by its trials (compiled only for the points this
  // shard runs).
  std::vector<std::shared_ptr<const sim::Model>> models(points.size());
  for (const int w : items) {
    const int point = w / options.trials;
    if (!models[point]) models[point] = sim::CompileModel(setups[point].world, setups[point].robot);
  }
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const RadiusExperimentOptions radius_options;
  const SeparationExperimentOptions separation_options;
  const UmbmarkOptions umbmark_options;
  const std::vector<Row> rows = RunTrials<Row>(
      static_cast<int>(items.size()), options.jobs,
      [&](int i) {
        const int w = items[i];
        Row row;
        row.point = w / options.trials;
        row.trial = w % options.trials;
        const RunSetup& setup = setups[row.point];
        const std::uint64_t point_seed = TrialSeed(setup.seed, row.point);
        const sim::RobotSpec& robot = setup.robot;
        const double two_pi = 2.0 * std::numbers::pi;
        if (options.experiment == "radius") {
          const RadiusTrial t = RunRadiusTrial(models[row.point], radius_options, point_seed,
                                               row.trial, options.cancel);
          row.estimate = t.radius_m;
          row.truth = 0.5 * (robot.wheel_radius_left + robot.wheel_radius_right);
          row.secondary = t.tape_m;
          // The no-slip prediction: equal wheel angles phi (the odometry stops at the distance),
          // an arc turning theta = (r_R - r_L) phi / b, whose chord the tape measures.
          const double phi = radius_options.distance_m / robot.nominal.wheel_radius;
          const double theta =
              (robot.wheel_radius_right - robot.wheel_radius_left) * phi / robot.wheel_separation;
          const double half = 0.5 * theta;
          row.prediction = row.truth * (std::abs(half) < 1e-9 ? 1.0 : std::sin(half) / half);
          row.quantization_bound = row.truth * two_pi / (robot.encoder.ticks_per_rev * phi);
        } else if (options.experiment == "separation") {
          const SeparationTrial t = RunSeparationTrial(models[row.point], separation_options,
                                                       point_seed, row.trial, options.cancel);
          row.estimate = t.separation_m;
          row.truth = robot.wheel_separation;
          row.secondary = t.half_track_m;
          // One tick per wheel over N turns: 2 r / (N ticks_per_rev) of separation.
          row.quantization_bound = 2.0 * robot.nominal.wheel_radius /
                                   (separation_options.turns * robot.encoder.ticks_per_rev);
        } else {
          const UmbmarkResult u = RunUmbmark(setup.world, robot, umbmark_options,
                                             TrialSeed(point_seed, row.trial), 1, options.cancel);
          row.estimate = u.e_b;
          row.truth = robot.wheel_separation / robot.nominal.wheel_separation;
          row.secondary = u.e_d;
        }
        const int finished = ++done;
        if (options.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          const int width = 40;
          const int filled = width * finished / static_cast<int>(items.size());
          log << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] "
              << finished << "/" << items.size() << std::flush;
          if (finished == static_cast<int>(items.size())) log << "\n";
        }
        return row;
      },
      options.cancel);
  nlohmann::json meta = Metadata(options);
  meta["shard"] = options.shard;
  meta["rows"] = rows.size();
  WriteOutputs(meta, options.axes, rows, options.shards == 1, options.out_dir);
  log << "wrote " << options.out_dir << "/"
      << (options.shards == 1
              ? "{trials.csv,sweep.csv,sweep.md,sweep.png,sweep.json}\n"
              : "{trials.csv,sweep.json} (merge the shards with `odolab sweep merge`)\n");
  return meta;
}

nlohmann::json MergeSweep(const std::vector<std::string>& part_dirs, const std::string& out_dir,
                          std::ostream& log) {
  if (part_dirs.empty()) throw InputError("sweep merge", 0, "", "give the shards' folders");
  nlohmann::json meta;
  std::vector<SweepAxis> axes;
  std::vector<Row> rows;
  std::vector<int> shards_seen;
  for (const std::string& dir : part_dirs) {
    const std::string meta_path = (std::filesystem::path(dir) / "sweep.json").string();
    std::ifstream in(meta_path);
    if (!in) throw InputError(meta_path, 0, "", "cannot open (is this a sweep folder?)");
    nlohmann::json part;
    try {
      part = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(meta_path, 0, "", std::string("invalid JSON: ") + e.what());
    }
    nlohmann::json common = part;
    common.erase("shard");
    common.erase("rows");
    if (meta.is_null()) {
      meta = common;
      for (const auto& a : part["axes"]) {
        axes.push_back({a["key"].get<std::string>(), a["values"].get<std::vector<std::string>>()});
      }
    } else if (common != meta) {
      throw InputError(meta_path, 0, "", "belongs to a different sweep than " + part_dirs.front());
    }
    shards_seen.push_back(part["shard"].get<int>());
    const std::string csv_path = (std::filesystem::path(dir) / "trials.csv").string();
    std::ifstream csv(csv_path);
    if (!csv) throw InputError(csv_path, 0, "", "cannot open");
    std::string line;
    std::getline(csv, line);  // header
    int number = 1;
    while (std::getline(csv, line)) {
      ++number;
      std::vector<std::string> fields;
      std::stringstream split(line);
      for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
      if (line.back() == ',') fields.push_back("");
      if (fields.size() != axes.size() + 7) {
        throw InputError(csv_path, number, "",
                         "expected " + std::to_string(axes.size() + 7) + " fields");
      }
      Row r;
      r.point = static_cast<int>(ParseNumber(fields[0], csv_path, number));
      const std::size_t k = 1 + axes.size();
      r.trial = static_cast<int>(ParseNumber(fields[k], csv_path, number));
      r.estimate = ParseNumber(fields[k + 1], csv_path, number);
      r.truth = ParseNumber(fields[k + 2], csv_path, number);
      r.prediction = ParseNumber(fields[k + 3], csv_path, number);
      r.quantization_bound = ParseNumber(fields[k + 4], csv_path, number);
      r.secondary = ParseNumber(fields[k + 5], csv_path, number);
      rows.push_back(r);
    }
  }
  const int shards = meta["shards"].get<int>();
  std::sort(shards_seen.begin(), shards_seen.end());
  for (int k = 0; k < shards; ++k) {
    if (k >= static_cast<int>(shards_seen.size()) || shards_seen[k] != k) {
      throw InputError("sweep merge", 0, "",
                       "shard " + std::to_string(k) + " of " + std::to_string(shards) +
                           " is missing or repeated");
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.point != b.point ? a.point < b.point : a.trial < b.trial;
  });
  const int expected = static_cast<int>(GridPoints(axes).size()) * meta["trials"].get<int>();
  if (static_cast<int>(rows.size()) != expected) {
    throw InputError("sweep merge", 0, "",
                     "the parts hold " + std::to_string(rows.size()) + " trials, the sweep has " +
                         std::to_string(expected));
  }
  meta["shards"] = 1;
  meta["shard"] = 0;
  meta["rows"] = rows.size();
  meta["merged_from_shards"] = shards;
  WriteOutputs(meta, axes, rows, true, out_dir);
  log << "merged " << part_dirs.size() << " shards (" << rows.size() << " trials) into " << out_dir
      << "\n";
  return meta;
}

}  // namespace odolab::tools
