#include "tools/cli/recording_files.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mapper/base/input_error.h"
#include "mapper/base/input_file.h"

namespace odolab::tools {
namespace {

namespace fs = std::filesystem;

// A t_s,x_m,y_m,yaw_rad file (the unit-less t,x,y,yaw header of older recordings too).
std::vector<mapper::StampedPose> ReadPoses(const fs::path& path) {
  base::RequireRegularInput(path.string(), "pose file", std::numeric_limits<std::uint64_t>::max());
  std::ifstream in(path);
  if (!in) throw base::InputError(path.string(), 0, "", "cannot open");
  std::string line;
  if (!std::getline(in, line) || (line != "t_s,x_m,y_m,yaw_rad" && line != "t,x,y,yaw")) {
    throw base::InputError(path.string(), 1, "",
                           "expected the header t_s,x_m,y_m,yaw_rad, got '" + line + "'");
  }
  std::vector<mapper::StampedPose> poses;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    double v[4];
    std::stringstream fields(line);
    std::string field;
    for (int k = 0; k < 4; ++k) {
      if (!std::getline(fields, field, ',')) {
        throw base::InputError(path.string(), number, "",
                               "expected 4 fields, got " + std::to_string(k));
      }
      char* end = nullptr;
      v[k] = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0' || !std::isfinite(v[k])) {
        throw base::InputError(
            path.string(), number, "",
            "'" + field + "' is not a finite number (field " + std::to_string(k + 1) + ")");
      }
    }
    if (std::getline(fields, field, ',')) {
      throw base::InputError(path.string(), number, "", "expected 4 fields, got more");
    }
    if (!poses.empty() && v[0] < poses.back().stamp_s) {
      throw base::InputError(path.string(), number, "t_s", "time steps backwards");
    }
    poses.push_back({v[0], {v[1], v[2], base::WrapAngle(v[3])}});
  }
  if (poses.empty()) throw base::InputError(path.string(), 0, "", "no poses");
  return poses;
}

double Number(const nlohmann::json& scan, const char* key, const fs::path& path, int line) {
  if (!scan.contains(key) || !scan[key].is_number()) {
    throw base::InputError(path.string(), line, key, "missing or not a number");
  }
  return scan[key].get<double>();
}

std::vector<base::LaserScan> ReadScans(const fs::path& path) {
  base::RequireRegularInput(path.string(), "scan file", std::numeric_limits<std::uint64_t>::max());
  std::ifstream in(path);
  if (!in) throw base::InputError(path.string(), 0, "", "cannot open");
  std::vector<base::LaserScan> scans;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw base::InputError(path.string(), number, "", std::string("invalid JSON: ") + e.what());
    }
    if (!j.is_object()) throw base::InputError(path.string(), number, "", "expected an object");
    base::LaserScan scan;
    scan.stamp_s = Number(j, "stamp", path, number);
    scan.angle_min_rad = Number(j, "angle_min", path, number);
    scan.angle_increment_rad = Number(j, "angle_increment", path, number);
    scan.range_min_m = Number(j, "range_min", path, number);
    scan.range_max_m = Number(j, "range_max", path, number);
    scan.time_increment_s =
        j.contains("time_increment") ? Number(j, "time_increment", path, number) : 0.0;
    scan.scan_time_s = j.contains("scan_time") ? Number(j, "scan_time", path, number) : 0.0;
    if (!j.contains("ranges") || !j["ranges"].is_array()) {
      throw base::InputError(path.string(), number, "ranges", "missing or not a list");
    }
    for (const nlohmann::json& r : j["ranges"]) {
      if (r.is_null()) {
        scan.ranges_m.push_back(std::numeric_limits<float>::infinity());
      } else if (r.is_number()) {
        scan.ranges_m.push_back(r.get<float>());
      } else {
        throw base::InputError(path.string(), number, "ranges", "expected numbers or null");
      }
    }
    if (!scans.empty() && scan.stamp_s < scans.back().stamp_s) {
      throw base::InputError(path.string(), number, "stamp", "time steps backwards");
    }
    scans.push_back(std::move(scan));
  }
  if (scans.empty()) throw base::InputError(path.string(), 0, "", "no scans");
  return scans;
}

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) return fields;
    begin = comma + 1;
  }
}

// A CSV file whose header is 'header', optionally followed by the columns 'optional' (the truth
// a drive's recording adds, checked but not used): calls 'row' with each non-empty row's fields
// (as many as the header has), its line and the header's column names.
using CsvRow = std::function<void(const std::vector<std::string>& fields, int line,
                                  const std::vector<std::string>& columns)>;
void ReadCsv(const fs::path& path, const char* what, const std::string& header,
             const std::string& optional, const CsvRow& row) {
  base::RequireRegularInput(path.string(), what, std::numeric_limits<std::uint64_t>::max());
  std::ifstream in(path);
  if (!in) throw base::InputError(path.string(), 0, "", "cannot open");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != header && line != header + "," + optional) {
    throw base::InputError(path.string(), 1, "",
                           "expected the header " + header + " (optionally followed by ," +
                               optional + "), got '" + line + "'");
  }
  const std::vector<std::string> columns = SplitCommas(line);
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitCommas(line);
    if (fields.size() != columns.size()) {
      throw base::InputError(path.string(), number, "",
                             "expected " + std::to_string(columns.size()) + " fields, got " +
                                 std::to_string(fields.size()));
    }
    row(fields, number, columns);
  }
}

// Field k of a CSV row as a finite number, else an error naming its column.
double CsvNumber(const fs::path& path, int line, const std::vector<std::string>& fields,
                 const std::vector<std::string>& columns, std::size_t k) {
  char* end = nullptr;
  const double v = std::strtod(fields[k].c_str(), &end);
  if (fields[k].empty() || end == fields[k].c_str() || *end != '\0' || !std::isfinite(v)) {
    throw base::InputError(path.string(), line, columns[k],
                           "'" + fields[k] + "' is not a finite number");
  }
  return v;
}

// A beacons.csv: t_s,anchor,range_m (an empty range: no reading), and in a drive's recording
// the truth columns true_range_m,line_of_sight.
std::vector<RecordedRange> ReadBeacons(const fs::path& path) {
  std::vector<RecordedRange> rows;
  ReadCsv(path, "beacon file", "t_s,anchor,range_m", "true_range_m,line_of_sight",
          [&](const std::vector<std::string>& fields, int number,
              const std::vector<std::string>& columns) {
            RecordedRange row;
            row.line = number;
            row.stamp_s = CsvNumber(path, number, fields, columns, 0);
            row.anchor = fields[1];
            if (row.anchor.empty()) {
              throw base::InputError(path.string(), number, "anchor", "is empty");
            }
            if (!fields[2].empty()) {
              row.range_m = CsvNumber(path, number, fields, columns, 2);
              if (*row.range_m < 0.0) {
                throw base::InputError(path.string(), number, "range_m",
                                       "a range cannot be negative, got " + fields[2]);
              }
            }
            if (fields.size() == 5) {
              CsvNumber(path, number, fields, columns, 3);
              if (fields[4] != "0" && fields[4] != "1") {
                throw base::InputError(path.string(), number, "line_of_sight",
                                       "expected 0 or 1, got '" + fields[4] + "'");
              }
            }
            if (!rows.empty() && row.stamp_s < rows.back().stamp_s) {
              throw base::InputError(path.string(), number, "t_s", "time steps backwards");
            }
            rows.push_back(std::move(row));
          });
  if (rows.empty()) throw base::InputError(path.string(), 0, "", "no ranges");
  return rows;
}

// A gyro.csv: t_s,yaw_rate_radps, and in a drive's recording the truth column
// true_yaw_rate_radps.
std::vector<base::GyroSample> ReadGyro(const fs::path& path) {
  std::vector<base::GyroSample> samples;
  ReadCsv(path, "gyro file", "t_s,yaw_rate_radps", "true_yaw_rate_radps",
          [&](const std::vector<std::string>& fields, int number,
              const std::vector<std::string>& columns) {
            base::GyroSample g;
            for (std::size_t k = 0; k < fields.size(); ++k) {
              const double v = CsvNumber(path, number, fields, columns, k);
              if (k == 0) g.stamp_s = v;
              if (k == 1) g.yaw_rate_radps = v;
            }
            if (!samples.empty() && g.stamp_s <= samples.back().stamp_s) {
              throw base::InputError(path.string(), number, "t_s", "time must increase");
            }
            samples.push_back(g);
          });
  if (samples.empty()) throw base::InputError(path.string(), 0, "", "no samples");
  return samples;
}

}  // namespace

Scenario ReadRecordingFolder(const std::string& dir, const std::string& world,
                             Recording& recording) {
  const fs::path folder(dir);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw base::InputError("--from", 0, "", "'" + dir + "' is not a folder");
  }
  Scenario scenario;
  scenario.source = dir;
  MappingRunOptions& run = scenario.run;
  const fs::path summary_path = folder / "summary.json";
  if (fs::exists(summary_path, ec)) {
    base::RequireRegularInput(summary_path.string(), "summary.json", base::kMaxTextInputBytes);
    std::ifstream in(summary_path);
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw base::InputError(summary_path.string(), 0, "",
                             std::string("invalid JSON: ") + e.what());
    }
    const nlohmann::json config = summary.value("config", nlohmann::json::object());
    const auto text = [&](const nlohmann::json& j, const char* key) {
      return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
    };
    const nlohmann::json w = config.value("world", nlohmann::json::object());
    const nlohmann::json r = config.value("robot", nlohmann::json::object());
    // The file it was made from where it still is, else the shipped name.
    run.world = fs::exists(text(w, "source"), ec) ? text(w, "source") : text(w, "name");
    if (run.world.empty()) run.world = text(summary, "world");
    run.robot = fs::exists(text(r, "source"), ec) ? text(r, "source") : text(r, "preset");
    if (run.robot.empty()) run.robot = summary.contains("robot") ? text(summary, "robot") : "";
    if (run.robot.empty()) run.robot = "waffle_pi";
    if (config.contains("seed") && config["seed"].is_number_unsigned()) {
      run.seed = config["seed"].get<std::uint64_t>();
    }
    for (const nlohmann::json& o : config.value("overrides", nlohmann::json::array())) {
      if (o.is_object() && o.contains("key") && o.contains("value")) {
        run.overrides.push_back({o["key"].get<std::string>(), o["value"].get<std::string>()});
      }
    }
  }
  if (!world.empty()) run.world = world;
  if (run.world.empty()) {
    throw base::InputError("--world", 0, "",
                           "'" + dir + "' has no summary.json naming its world: give --world");
  }
  recording.scans = ReadScans(folder / "scans.jsonl");
  recording.odometry = ReadPoses(folder / "odometry.csv");
  if (fs::exists(folder / "truth.csv", ec)) recording.truth = ReadPoses(folder / "truth.csv");
  if (fs::exists(folder / "gyro.csv", ec)) recording.gyro = ReadGyro(folder / "gyro.csv");
  if (fs::exists(folder / "beacons.csv", ec)) {
    recording.beacons_path = (folder / "beacons.csv").string();
    recording.beacons = ReadBeacons(folder / "beacons.csv");
  }
  return scenario;
}

}  // namespace odolab::tools
