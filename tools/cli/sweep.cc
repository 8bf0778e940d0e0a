#include "tools/cli/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/input_file.h"
#include "sim/model.h"
#include "tools/cli/output_set.h"
#include "tools/cli/run_config.h"
#include "tools/lab/calibration/experiment_registry.h"
#include "tools/lab/calibration/experiments.h"
#include "tools/lab/calibration/statistics.h"
#include "tools/render/sweep_plot.h"

namespace odolab::tools {
namespace {

using base::InputError;

using Row = SweepRow;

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

nlohmann::json Metadata(const SweepOptions& o) {
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : o.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  nlohmann::json sets = nlohmann::json::array();
  for (const Override& s : o.overrides) sets.push_back(s.key + "=" + s.value);
  return {{"odolab_version", OdolabVersion()},
          {"experiment", o.experiment},
          {"world", o.world},
          {"robot", o.robot},
          {"axes", axes},
          {"set", sets},
          {"trials", o.trials},
          {"seed", o.seed},
          {"shards", o.shards}};
}

std::string RowsCsv(const std::vector<Row>& rows, const std::vector<SweepAxis>& axes,
                    const std::vector<std::vector<std::string>>& points,
                    const Experiment& experiment) {
  std::string out = "point";
  for (const SweepAxis& a : axes) out.append(",").append(a.key);
  out.append(",trial");
  for (const char* column : {"estimate", "truth", "prediction", "quantization_bound"}) {
    out.append(",").append(ColumnName(column, experiment));
  }
  out.append(",").append(experiment.secondary).append(",incident\n");
  for (const Row& r : rows) {
    out += std::to_string(r.point);
    for (const std::string& v : points[r.point]) out.append(",").append(v);
    // Piece by piece: g++ 12 warns falsely (-Wrestrict) about long operator+ chains.
    for (const std::string& field :
         {std::to_string(r.trial), Number(r.estimate), Number(r.truth), Number(r.prediction),
          Number(r.quantization_bound), Number(r.secondary), r.incident}) {
      out.append(",").append(field);
    }
    out.append("\n");
  }
  return out;
}

// Every file a sweep may write (a shard writes only trials.csv and sweep.json: the summaries of
// an earlier complete run in the folder are removed when it commits).
const std::vector<std::string> kSweepOutputs = {"trials.csv", "sweep.csv", "sweep.md", "sweep.png",
                                                "sweep.json"};

// Writes trials.csv, sweep.json and (complete runs) the summary files, all or none. Returns
// sweep.csv's rows as JSON objects (empty for a shard).
nlohmann::json WriteOutputs(const nlohmann::json& meta, const std::vector<SweepAxis>& axes,
                            const std::vector<Row>& rows, bool complete, OutputSet& files) {
  const std::filesystem::path out = files.dir();
  const auto points = GridPoints(axes);
  const Experiment* experiment = FindExperiment(meta["experiment"].get<std::string>());
  if (experiment == nullptr) throw std::logic_error("sweep: unknown experiment");
  files.Write("trials.csv", RowsCsv(rows, axes, points, *experiment));
  std::vector<PointSummary> summaries;
  nlohmann::json point_rows = nlohmann::json::array();
  if (complete) {
    summaries = SummarizePoints(rows, static_cast<int>(points.size()));
    std::string csv = "point";
    std::string md = "|";
    for (const SweepAxis& a : axes) {
      csv.append(",").append(a.key);
      md.append(" ").append(a.key).append(" |");
    }
    csv += ",trials,failed";
    for (const char* column : {"mean", "std", "ci95_lo", "ci95_hi", "truth", "bias"}) {
      csv.append(",").append(ColumnName(column, *experiment));
    }
    csv.append(",relative_bias,")
        .append(ColumnName("predicted_bias", *experiment))
        .append(",")
        .append(ColumnName("quantization_bound", *experiment))
        .append("\n");
    md +=
        " trials | failed | estimate (mean +- std) | 95% CI | truth | bias | relative bias | "
        "predicted bias | quantization bound |\n|";
    for (std::size_t i = 0; i < axes.size() + 9; ++i) md += "---|";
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
           {std::to_string(s.estimate.n), std::to_string(s.failed), Number(s.estimate.mean),
            Number(s.estimate.stddev), Number(s.estimate.ci95_lo), Number(s.estimate.ci95_hi),
            Number(s.truth), Number(bias), Number(bias / s.truth), Number(predicted),
            Number(s.quantization_bound)}) {
        csv.append(",").append(field);
      }
      // The same row as JSON (null for what the CSV leaves empty).
      nlohmann::json values = nlohmann::json::object();
      for (std::size_t a = 0; a < axes.size(); ++a) values[axes[a].key] = points[p][a];
      const auto number = [](double v) {
        return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
      };
      nlohmann::json row = {
          {"point", p}, {"values", values}, {"trials", s.estimate.n}, {"failed", s.failed}};
      const char* const columns[] = {"mean", "std", "ci95_lo", "ci95_hi", "truth", "bias"};
      const double numbers[] = {s.estimate.mean,    s.estimate.stddev, s.estimate.ci95_lo,
                                s.estimate.ci95_hi, s.truth,           bias};
      for (int c = 0; c < 6; ++c) row[ColumnName(columns[c], *experiment)] = number(numbers[c]);
      row["relative_bias"] = number(bias / s.truth);
      row[ColumnName("predicted_bias", *experiment)] = number(predicted);
      row[ColumnName("quantization_bound", *experiment)] = number(s.quantization_bound);
      point_rows.push_back(std::move(row));
      csv.append("\n");
      const auto short_number = [](double v) {
        if (std::isnan(v)) return std::string("-");
        char text[32];
        std::snprintf(text, sizeof text, "%+.3g", v);
        return std::string(text);
      };
      char cells[512];
      std::snprintf(
          cells, sizeof cells,
          " %d | %d | %.6g +- %.2g | [%.6g, %.6g] | %.6g | %+.3g | %+.3g %% | %s | %s |\n",
          s.estimate.n, s.failed, s.estimate.mean, s.estimate.stddev, s.estimate.ci95_lo,
          s.estimate.ci95_hi, s.truth, bias, 100 * bias / s.truth, short_number(predicted).c_str(),
          short_number(s.quantization_bound).c_str());
      md += cells;
    }
    files.Write("sweep.csv", csv);
    files.Write("sweep.md", "# " + meta["experiment"].get<std::string>() + " sweep\n\n" + md);
    files.WriteImage("sweep.png", RenderSweepPlot(meta["experiment"].get<std::string>() +
                                                      " sweep: the bias against " + axes[0].key,
                                                  QuantityOf(meta["experiment"].get<std::string>()),
                                                  axes, points, summaries));
  }
  files.Write("sweep.json", meta.dump(2) + "\n");
  files.Commit();
  // A point with no valid trial has no estimate: the sweep failed there.
  for (std::size_t p = 0; p < summaries.size(); ++p) {
    if (summaries[p].estimate.n > 0) continue;
    std::string where;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      where += (a ? " " : "") + axes[a].key + "=" + points[p][a];
    }
    std::string incident;
    for (const Row& r : rows) {
      if (r.point == static_cast<int>(p) && !r.incident.empty()) incident = r.incident;
    }
    throw std::runtime_error("sweep: point " + std::to_string(p) + " (" + where +
                             ") has no valid trial (" + incident + "); " + out.string() +
                             " holds the sweep with that point's failed trials");
  }
  return point_rows;
}

// Every grid point's setup, loaded and checked (with the flags) before any trial runs.
std::vector<RunSetup> LoadSweepSetups(const SweepOptions& options) {
  if (options.axes.empty()) throw InputError("--vary", 0, "", "at least one --vary is required");
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards) {
    throw InputError("--shard", 0, "", "expected K/N with 0 <= K < N");
  }
  if (FindExperiment(options.experiment) == nullptr) {
    throw InputError("--experiment", 0, "", "must be radius, separation or umbmark");
  }
  // One value per key: a key varied twice, or varied and also --set, is a conflict to settle.
  for (std::size_t a = 0; a < options.axes.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (options.axes[a].key == options.axes[b].key) {
        throw InputError("--vary", 0, options.axes[a].key, "is varied twice; give it one --vary");
      }
    }
    for (const Override& o : options.overrides) {
      if (o.key == options.axes[a].key) {
        throw InputError("--vary", 0, o.key, "is also given by --set; give it one value source");
      }
    }
  }
  CheckSweepSize(options.axes, options.trials, options.shards);
  const auto points = GridPoints(options.axes);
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
  return setups;
}

}  // namespace

void CheckSweep(const SweepOptions& options) { LoadSweepSetups(options); }

nlohmann::json RunSweep(const SweepOptions& options, std::ostream& log) {
  const std::vector<RunSetup> setups = LoadSweepSetups(options);
  const auto points = GridPoints(options.axes);
  const Experiment* experiment = FindExperiment(options.experiment);
  // The outputs' folder is checked (and made) before the trials run, not after.
  OutputSet files(options.out_dir, kSweepOutputs, options.cancel);
  std::vector<int> items;
  // Within the limits (CheckSweepSize) an int counts every item; computed in 64 bits all the same.
  const std::int64_t total = static_cast<std::int64_t>(points.size()) * options.trials;
  for (std::int64_t w = options.shard; w < total; w += options.shards) {
    items.push_back(static_cast<int>(w));
  }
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
  std::vector<std::uint64_t> seeds;
  for (const RunSetup& setup : setups) seeds.push_back(setup.seed);
  const auto progress = [&](int finished, int count) {
    if (!options.progress) return;
    const int width = 40;
    const int filled = width * finished / count;
    log << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << finished
        << "/" << count << std::flush;
    if (finished == count) log << "\n";
  };
  const std::vector<Row> rows = RunSweepItems(*experiment, models, seeds, items, options.trials,
                                              options.jobs, progress, options.cancel);
  nlohmann::json meta = Metadata(options);
  {
    // The resolved configuration the grid's axes vary from.
    const RunSetup base =
        LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
    meta["config"] = RunConfigJson(base.world, base.robot, options.overrides, base.seed,
                                   RadiusExperimentOptions{}.dt_s);
  }
  meta["shard"] = options.shard;
  meta["rows"] = rows.size();
  nlohmann::json point_rows = WriteOutputs(meta, options.axes, rows, options.shards == 1, files);
  log << "wrote " << options.out_dir << "/"
      << (options.shards == 1
              ? "{trials.csv,sweep.csv,sweep.md,sweep.png,sweep.json}\n"
              : "{trials.csv,sweep.json} (merge the shards with `odolab sweep merge`)\n");
  if (options.shards == 1) meta["points"] = std::move(point_rows);
  return meta;
}

namespace {

// One shard's sweep.json, checked: parts are input, and every field the merge uses must be there
// with its type and range.
struct PartMeta {
  nlohmann::json common;  // everything but shard and rows: the same in every part of one sweep
  std::vector<SweepAxis> axes;
  int trials = 0;
  int shards = 0;
  int shard = 0;
};

PartMeta ReadPartMeta(const std::string& path) {
  const std::string text = base::ReadInputFile(path, "sweep.json");
  nlohmann::json part;
  try {
    part = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, "", std::string("invalid JSON: ") + e.what());
  }
  PartMeta m;
  const auto field = [&](const char* key) -> const nlohmann::json& {
    if (!part.is_object() || !part.contains(key)) throw InputError(path, 0, key, "missing");
    return part[key];
  };
  const auto whole = [&](const char* key, std::int64_t lo, std::int64_t hi) {
    const nlohmann::json& v = field(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi) {
      throw InputError(path, 0, key,
                       "expected a whole number in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "], got " + v.dump());
    }
    return static_cast<int>(v.get<std::int64_t>());
  };
  const nlohmann::json& experiment = field("experiment");
  if (!experiment.is_string() || FindExperiment(experiment.get<std::string>()) == nullptr) {
    throw InputError(path, 0, "experiment", "must be radius, separation or umbmark");
  }
  m.trials = whole("trials", 1, 1000000);
  m.shards = whole("shards", 1, kMaxSweepTrials);
  m.shard = whole("shard", 0, m.shards - 1);
  const nlohmann::json& axes = field("axes");
  if (!axes.is_array() || axes.empty())
    throw InputError(path, 0, "axes", "expected a list of axes");
  for (const nlohmann::json& a : axes) {
    if (!a.is_object() || !a.contains("key") || !a["key"].is_string() || !a.contains("values") ||
        !a["values"].is_array() || a["values"].empty()) {
      throw InputError(path, 0, "axes", "each axis needs a key and a list of values");
    }
    SweepAxis axis{a["key"].get<std::string>(), {}};
    for (const nlohmann::json& v : a["values"]) {
      if (!v.is_string()) throw InputError(path, 0, "axes", "values must be strings");
      axis.values.push_back(v.get<std::string>());
    }
    m.axes.push_back(std::move(axis));
  }
  try {
    CheckSweepSize(m.axes, m.trials, m.shards);
  } catch (const InputError& e) {
    throw InputError(path, 0, "axes", e.message());
  }
  m.common = part;
  m.common.erase("shard");
  m.common.erase("rows");
  return m;
}

// A whole number in [0, limit) from a trials.csv field.
int ReadIndex(const std::string& text, int limit, const char* key, const std::string& file,
              int line) {
  const double v = ParseNumber(text, file, line);
  if (!(v >= 0 && v < limit && v == std::floor(v))) {
    throw InputError(file, line, key,
                     "'" + text + "' is not a whole number in [0, " + std::to_string(limit) + ")");
  }
  return static_cast<int>(v);
}

}  // namespace

nlohmann::json MergeSweep(const std::vector<std::string>& part_dirs, const std::string& out_dir,
                          std::ostream& log) {
  if (part_dirs.empty()) throw InputError("sweep merge", 0, "", "give the shards' folders");
  PartMeta first;
  std::vector<Row> rows;
  std::vector<int> shards_seen;
  // Per item: the part (index into part_dirs) and trials.csv line that hold it; line 0: none yet.
  std::vector<std::pair<int, int>> seen;
  for (std::size_t part_index = 0; part_index < part_dirs.size(); ++part_index) {
    const std::string& dir = part_dirs[part_index];
    const std::string meta_path = (std::filesystem::path(dir) / "sweep.json").string();
    std::error_code ec;
    if (!std::filesystem::exists(meta_path, ec)) {
      throw InputError(meta_path, 0, "", "cannot open (is this a sweep folder?)");
    }
    const PartMeta part = ReadPartMeta(meta_path);
    if (first.common.is_null()) {
      first = part;
      seen.assign(static_cast<std::size_t>(GridPointCount(first.axes)) * first.trials, {0, 0});
    } else if (part.common != first.common) {
      throw InputError(meta_path, 0, "", "belongs to a different sweep than " + part_dirs.front());
    }
    shards_seen.push_back(part.shard);
    const std::size_t columns = first.axes.size() + 8;
    const auto points = GridPoints(first.axes);
    const std::string csv_path = (std::filesystem::path(dir) / "trials.csv").string();
    base::RequireRegularInput(csv_path, "trials.csv", std::numeric_limits<std::uint64_t>::max());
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
      if (!line.empty() && line.back() == ',') fields.push_back("");
      if (fields.size() != columns) {
        throw InputError(csv_path, number, "", "expected " + std::to_string(columns) + " fields");
      }
      Row r;
      r.point = ReadIndex(fields[0], static_cast<int>(points.size()), "point", csv_path, number);
      for (std::size_t a = 0; a < first.axes.size(); ++a) {
        if (fields[1 + a] != points[r.point][a]) {
          throw InputError(csv_path, number, first.axes[a].key,
                           "'" + fields[1 + a] + "' is not point " + std::to_string(r.point) +
                               "'s value '" + points[r.point][a] + "'");
        }
      }
      const std::size_t k = 1 + first.axes.size();
      r.trial = ReadIndex(fields[k], first.trials, "trial", csv_path, number);
      r.estimate = ParseNumber(fields[k + 1], csv_path, number);
      r.truth = ParseNumber(fields[k + 2], csv_path, number);
      r.prediction = ParseNumber(fields[k + 3], csv_path, number);
      r.quantization_bound = ParseNumber(fields[k + 4], csv_path, number);
      r.secondary = ParseNumber(fields[k + 5], csv_path, number);
      r.incident = fields[k + 6];
      for (std::size_t at = 0; !r.incident.empty() && at <= r.incident.size();) {
        const std::size_t plus = std::min(r.incident.find('+', at), r.incident.size());
        const std::string word = r.incident.substr(at, plus - at);
        if (word != "contact" && word != "stuck" && word != "time_limit") {
          throw InputError(csv_path, number, "incident",
                           "'" + r.incident + "' is not contact, stuck or time_limit");
        }
        at = plus + 1;
      }
      if (!std::isfinite(r.truth)) {
        throw InputError(csv_path, number, "truth", "must be a finite number");
      }
      if (r.incident.empty() && !std::isfinite(r.estimate)) {
        throw InputError(csv_path, number, "estimate",
                         "a valid trial (no incident) needs a finite estimate");
      }
      const std::int64_t item = static_cast<std::int64_t>(r.point) * first.trials + r.trial;
      if (item % part.shards != part.shard) {
        throw InputError(csv_path, number, "",
                         "point " + std::to_string(r.point) + " trial " + std::to_string(r.trial) +
                             " is not shard " + std::to_string(part.shard) + "'s work");
      }
      std::pair<int, int>& holder = seen[static_cast<std::size_t>(item)];
      if (holder.second != 0) {
        throw InputError(
            csv_path, number, "",
            "point " + std::to_string(r.point) + " trial " + std::to_string(r.trial) + " repeats " +
                (std::filesystem::path(part_dirs[holder.first]) / "trials.csv").string() + ":" +
                std::to_string(holder.second));
      }
      holder = {static_cast<int>(part_index), number};
      rows.push_back(r);
    }
    if (csv.bad()) throw InputError(csv_path, number, "", "cannot read");
  }
  const int shards = first.shards;
  std::sort(shards_seen.begin(), shards_seen.end());
  for (int k = 0; k < shards; ++k) {
    if (k >= static_cast<int>(shards_seen.size()) || shards_seen[k] != k) {
      throw InputError("sweep merge", 0, "",
                       "shard " + std::to_string(k) + " of " + std::to_string(shards) +
                           " is missing or repeated");
    }
  }
  if (shards_seen.size() != static_cast<std::size_t>(shards)) {
    throw InputError("sweep merge", 0, "",
                     std::to_string(shards_seen.size()) + " parts for a sweep of " +
                         std::to_string(shards) + " shards");
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.point != b.point ? a.point < b.point : a.trial < b.trial;
  });
  if (rows.size() != seen.size()) {
    throw InputError("sweep merge", 0, "",
                     "the parts hold " + std::to_string(rows.size()) + " trials, the sweep has " +
                         std::to_string(seen.size()));
  }
  nlohmann::json meta = first.common;
  meta["shards"] = 1;
  meta["shard"] = 0;
  meta["rows"] = rows.size();
  meta["merged_from_shards"] = shards;
  OutputSet files(out_dir, kSweepOutputs, nullptr);
  nlohmann::json points = WriteOutputs(meta, first.axes, rows, true, files);
  log << "merged " << part_dirs.size() << " shards (" << rows.size() << " trials) into " << out_dir
      << "\n";
  meta["points"] = std::move(points);
  return meta;
}

}  // namespace odolab::tools
