#include "mapper/carmen_log.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <sstream>

#include "mapper/base/input_error.h"
#include "mapper/base/input_file.h"

namespace odolab::mapper {
namespace {

// The tokens of one line, with checked numeric access.
class Tokens {
 public:
  Tokens(std::vector<std::string> tokens, const std::string& file, int line)
      : tokens_(std::move(tokens)), file_(file), line_(line) {}

  std::size_t size() const { return tokens_.size(); }
  const std::string& message() const { return tokens_[0]; }
  const std::string& Token(std::size_t i) const { return tokens_[i]; }

  [[noreturn]] void Fail(const std::string& what) const {
    throw base::InputError(file_, line_, tokens_[0], what);
  }
  void Need(std::size_t count, const std::string& layout) const {
    if (tokens_.size() < count) {
      Fail("expected at least " + std::to_string(count) + " fields (" + layout + "), got " +
           std::to_string(tokens_.size()));
    }
  }
  // A line longer than its message's whole layout holds fields that would be silently dropped
  // (or, from a file with CR-only line ends, the next lines).
  void NeedAtMost(std::size_t count, const std::string& layout) const {
    if (tokens_.size() > count) {
      Fail("expected at most " + std::to_string(count) + " fields (" + layout + "), got " +
           std::to_string(tokens_.size()));
    }
  }
  double Number(std::size_t i, const char* field) const {
    if (i >= tokens_.size()) Fail(std::string("missing ") + field);
    const std::string& text = tokens_[i];
    char* end = nullptr;
    // Underflow (junk such as 1.08499e-42 in Intel's reset lines) is fine; overflow gives inf.
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
      Fail(std::string(field) + ": '" + text + "' is not a finite number (field " +
           std::to_string(i + 1) + ")");
    }
    return value;
  }
  int Count(std::size_t i, const char* field) const {
    const double value = Number(i, field);
    if (value < 0 || value > 100000 || value != std::floor(value)) {
      Fail(std::string(field) + " must be a whole number of readings, got '" + tokens_[i] + "'");
    }
    return static_cast<int>(value);
  }

 private:
  std::vector<std::string> tokens_;
  const std::string& file_;
  int line_;
};

base::Pose2 PoseAt(const Tokens& t, std::size_t i, const char* field) {
  return {t.Number(i, field), t.Number(i + 1, field), base::WrapAngle(t.Number(i + 2, field))};
}

// A CARMEN reading in odolab's convention (base::IsReturn): at or beyond the laser's maximum
// range it is CARMEN's no-return, so +inf (nothing within range); 0.0 stays "no reading".
// Compared in float, as the ranges are stored: a reading written as the maximum is a no-return.
float Range(double reading_m, double range_max_m) {
  const float r = static_cast<float>(reading_m);
  return r >= static_cast<float>(range_max_m) ? std::numeric_limits<float>::infinity() : r;
}

// FLASER / RLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_timestamp host logger_ts
// The readings are kept raw (range_max_m 0): the maximum range is known only once the whole log,
// PARAM lines included, has been read (ApplyMaxRange).
CarmenScan ReadFlaser(const Tokens& t, int line) {
  t.Need(2, "num_readings");
  const int n = t.Count(1, "num_readings");
  t.Need(2 + n + 7, "num_readings, ranges, laser pose, robot pose, timestamp");
  t.NeedAtMost(2 + n + 9,
               "num_readings, ranges, laser pose, robot pose, timestamp, host, logger_timestamp");
  CarmenScan out;
  out.line = line;
  out.message = t.message();
  double start = 0.0, increment = 0.0;
  GuessFlaserGeometry(n, start, increment);
  out.scan.angle_min_rad = start;
  out.scan.angle_increment_rad = increment;
  out.scan.range_min_m = 0.0;
  out.scan.ranges_m.resize(n);
  for (int i = 0; i < n; ++i) out.scan.ranges_m[i] = static_cast<float>(t.Number(2 + i, "range"));
  out.laser_pose = PoseAt(t, 2 + n, "laser pose");
  out.robot_pose = PoseAt(t, 5 + n, "robot pose");
  out.timestamp_s = t.Number(8 + n, "ipc_timestamp");
  out.scan.stamp_s = out.timestamp_s;
  return out;
}

// ROBOTLASER1 laser_type start_angle fov resolution max_range accuracy remission_mode n r_1..r_n
//   m rem_1..rem_m laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv forward_safety
//   side_safety turn_axis ipc_timestamp host logger_ts
CarmenScan ReadRobotLaser(const Tokens& t, int line) {
  t.Need(9,
         "laser_type, start_angle, fov, resolution, max_range, accuracy, remission_mode, "
         "num_readings");
  const int n = t.Count(8, "num_readings");
  t.Need(9 + n + 1, "ranges, num_remissions");
  const int m = t.Count(9 + n, "num_remissions");
  const std::size_t after = 10 + n + m;
  t.Need(after + 12,
         "remissions, laser pose, robot pose, tv, rv, safety distances, turn axis, timestamp");
  t.NeedAtMost(after + 14,
               "remissions, laser pose, robot pose, tv, rv, safety distances, turn axis, "
               "timestamp, host, logger_timestamp");
  CarmenScan out;
  out.line = line;
  out.message = t.message();
  out.scan.angle_min_rad = t.Number(2, "start_angle");
  out.scan.angle_increment_rad = t.Number(4, "angular_resolution");
  out.scan.range_min_m = 0.0;
  out.scan.range_max_m = t.Number(5, "maximum_range");
  if (!(out.scan.range_max_m > 0.0)) t.Fail("maximum_range must be > 0");
  out.scan.ranges_m.resize(n);
  for (int i = 0; i < n; ++i) {
    out.scan.ranges_m[i] = Range(t.Number(9 + i, "range"), out.scan.range_max_m);
  }
  out.laser_pose = PoseAt(t, after, "laser pose");
  out.robot_pose = PoseAt(t, after + 3, "robot pose");
  out.timestamp_s = t.Number(after + 11, "ipc_timestamp");
  out.scan.stamp_s = out.timestamp_s;
  return out;
}

// ODOM x y theta tv rv accel ipc_timestamp host logger_ts
CarmenOdometry ReadOdom(const Tokens& t, int line) {
  t.Need(8, "x, y, theta, tv, rv, accel, ipc_timestamp");
  t.NeedAtMost(10, "x, y, theta, tv, rv, accel, ipc_timestamp, host, logger_timestamp");
  CarmenOdometry out;
  out.line = line;
  out.pose = PoseAt(t, 1, "pose");
  out.tv_mps = t.Number(4, "tv");
  out.rv_radps = t.Number(5, "rv");
  out.timestamp_s = t.Number(7, "ipc_timestamp");
  return out;
}

// PARAM name value [host logger_ts]
// PARAM name value [host logger_timestamp]. A value may hold spaces where the line has more
// fields (fhw-corrected.log: "PARAM laser_frontlaser_resolution 1 0.0 nohost 0"): then the last
// two are the host and the timestamp, and the value is what lies between.
void ReadParam(const Tokens& t, int line, std::map<std::string, CarmenParam>& params) {
  t.Need(3, "name, value");
  std::string value = t.Token(2);
  for (std::size_t i = 3; t.size() > 5 && i + 2 < t.size(); ++i) value += " " + t.Token(i);
  params[t.Token(1)] = CarmenParam{line, value};
}

// The maximum range of one old-style stream: the option, else the PARAM, else the guess.
CarmenMaxRange ResolveMaxRange(const std::optional<double>& option, const char* param,
                               const CarmenLog& log) {
  if (option) return {*option, "--max-range"};
  const auto it = log.params.find(param);
  if (it == log.params.end()) {
    return {kCarmenGuessedMaxRangeM,
            "CARMEN's guess for a SICK LMS, no PARAM " + std::string(param)};
  }
  if (!(CarmenParamNumber(log, param, 0.0) > 0.0)) {
    throw base::InputError(log.path, it->second.line, param,
                           "'" + it->second.value + "' is not a range > 0 m");
  }
  return {CarmenParamNumber(log, param, 0.0),
          "PARAM " + std::string(param) + " (line " + std::to_string(it->second.line) + ")"};
}

void ApplyMaxRange(CarmenScan& s, const CarmenMaxRange& max_range) {
  s.scan.range_max_m = max_range.m;
  for (float& r : s.scan.ranges_m) r = Range(r, max_range.m);
}

// Reads a file line by line through zlib, which passes a plain file through unchanged.
class LineReader {
 public:
  // The longest line read: 64 MiB (the longest real CARMEN line is a few kB).
  static constexpr std::size_t kMaxLineBytes = 64u << 20;

  explicit LineReader(const std::string& path) : path_(path) {
    // A FIFO or device would block or never end: only a regular file is a log.
    base::RequireRegularInput(path, "log file", std::numeric_limits<std::uint64_t>::max());
    file_ = gzopen(path.c_str(), "rb");
    if (file_ == nullptr) throw base::InputError(path, 0, "", "cannot open log file");
    gzbuffer(file_, 1 << 17);
  }
  ~LineReader() { gzclose(file_); }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its end-of-line (LF, CRLF or a lone CR, as old Mac files end lines);
  // false at the end of the file.
  bool Next(std::string& text) {
    text.clear();
    for (;;) {
      if (at_ == buffer_.size() && !Fill()) {
        if (text.empty()) return false;
        ++line_;  // a last line without a newline
        return true;
      }
      const char* begin = buffer_.data() + at_;
      const char* end = buffer_.data() + buffer_.size();
      if (skip_lf_) {
        skip_lf_ = false;
        if (*begin == '\n') {
          ++at_;
          continue;
        }
      }
      const char* stop = begin;
      while (stop != end && *stop != '\n' && *stop != '\r') ++stop;
      text.append(begin, stop);
      at_ += static_cast<std::size_t>(stop - begin);
      if (text.size() > kMaxLineBytes) {
        throw base::InputError(path_, line_ + 1, "", "line is longer than 64 MiB");
      }
      if (stop != end) {
        skip_lf_ = *stop == '\r';
        ++at_;
        ++line_;
        return true;
      }
    }
  }
  int line() const { return line_; }

 private:
  // Reads the next block; false at the end of the file.
  bool Fill() {
    buffer_.resize(1 << 17);
    at_ = 0;
    const int n = gzread(file_, buffer_.data(), static_cast<unsigned>(buffer_.size()));
    int code = Z_OK;
    std::string message = gzerror(file_, &code);
    // The data read before damage is used first: the error is reported at the line it hits.
    if (n <= 0 && (n < 0 || (code != Z_OK && code != Z_STREAM_END))) {
      if (message.rfind(path_ + ": ", 0) == 0) message.erase(0, path_.size() + 2);  // zlib's prefix
      throw base::InputError(path_, line_ + 1, "", "damaged or truncated gzip data: " + message);
    }
    buffer_.resize(static_cast<std::size_t>(std::max(n, 0)));
    return n > 0;
  }

  std::string path_;
  gzFile file_ = nullptr;
  std::string buffer_;
  std::size_t at_ = 0;
  bool skip_lf_ = false;  // the last line ended in CR: a LF next is part of its end
  int line_ = 0;
};

}  // namespace

double CarmenParamNumber(const CarmenLog& log, const std::string& name, double fallback) {
  const auto it = log.params.find(name);
  if (it == log.params.end()) return fallback;
  const std::string& text = it->second.value;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
    throw base::InputError(log.path, it->second.line, name, "'" + text + "' is not a number");
  }
  return value;
}

void GuessFlaserGeometry(int beams, double& start_angle_rad, double& increment_rad) {
  const double degree = std::numbers::pi / 180.0;
  start_angle_rad = -std::numbers::pi / 2.0;
  if (beams == 181 || beams == 180) {
    increment_rad = degree;
  } else if (beams == 361 || beams == 360) {
    increment_rad = 0.5 * degree;
  } else if (beams == 401 || beams == 400) {
    increment_rad = 0.25 * degree;
  } else {
    increment_rad = beams > 1 ? std::numbers::pi / (beams - 1) : 0.0;
  }
}

CarmenLog ReadCarmenLog(const std::string& path, const CarmenOptions& options) {
  LineReader in(path);
  CarmenLog log;
  log.path = path;
  std::string text;
  while (in.Next(text)) {
    const int line = in.line();
    std::istringstream fields(text);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(std::move(token));
    if (tokens.empty() || tokens[0][0] == '#') continue;
    const Tokens t(std::move(tokens), path, line);
    if (t.message() == "FLASER" || t.message() == "RLASER") {
      log.scans.push_back(ReadFlaser(t, line));
    } else if (t.message() == "ROBOTLASER1") {
      log.scans.push_back(ReadRobotLaser(t, line));
    } else if (t.message() == "ODOM") {
      log.odometry.push_back(ReadOdom(t, line));
    } else if (t.message() == "PARAM") {
      ReadParam(t, line, log.params);
    } else {
      ++log.other_lines;
    }
  }
  log.front_max_range = ResolveMaxRange(options.front_max_range_m, "robot_front_laser_max", log);
  log.rear_max_range = ResolveMaxRange(options.rear_max_range_m, "robot_rear_laser_max", log);
  for (CarmenScan& s : log.scans) {
    if (s.message == "FLASER") ApplyMaxRange(s, log.front_max_range);
    if (s.message == "RLASER") ApplyMaxRange(s, log.rear_max_range);
  }
  // Raw logs can step backwards in time; consumers want time order.
  std::stable_sort(
      log.scans.begin(), log.scans.end(),
      [](const CarmenScan& a, const CarmenScan& b) { return a.timestamp_s < b.timestamp_s; });
  std::stable_sort(log.odometry.begin(), log.odometry.end(),
                   [](const CarmenOdometry& a, const CarmenOdometry& b) {
                     return a.timestamp_s < b.timestamp_s;
                   });
  return log;
}

}  // namespace odolab::mapper
