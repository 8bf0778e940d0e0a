#include "mapper/relations.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "mapper/base/input_error.h"
#include "mapper/base/input_file.h"

namespace odolab::mapper {
namespace {

ErrorStats Stats(const std::vector<double>& values) {
  ErrorStats s;
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  double sum = 0.0, sum_sq = 0.0;
  for (const double v : values) {
    sum += v;
    sum_sq += v * v;
    s.max = std::max(s.max, v);
  }
  s.mean = sum / n;
  s.mean_squared = sum_sq / n;
  double var = 0.0;
  for (const double v : values) var += (v - s.mean) * (v - s.mean);
  s.stddev = values.size() > 1 ? std::sqrt(var / (n - 1.0)) : 0.0;
  return s;
}

}  // namespace

std::vector<Relation> ParseRelations(const std::string& text, const std::string& file) {
  std::vector<Relation> relations;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[8];
    int count = 0;
    std::string token;
    while (fields >> token) {
      if (count == 8) {
        throw base::InputError(file, number, "",
                               "expected 8 numbers (timestamp1 timestamp2 x y z roll pitch yaw), "
                               "got more");
      }
      char* end = nullptr;
      v[count] = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(v[count])) {
        throw base::InputError(file, number, "",
                               "expected 8 numbers (timestamp1 timestamp2 x y z roll pitch yaw), "
                               "got '" +
                                   base::EscapeBytes(token) + "'");
      }
      ++count;
    }
    if (count != 8) {
      throw base::InputError(file, number, "",
                             "expected 8 numbers (timestamp1 timestamp2 x y z roll pitch yaw), "
                             "got " +
                                 std::to_string(count));
    }
    if (std::abs(v[4]) > 1e-6 || std::abs(v[5]) > 1e-6 || std::abs(v[6]) > 1e-6) {
      throw base::InputError(file, number, "",
                             "a relation outside the plane (z, roll and pitch must be 0)");
    }
    relations.push_back({number, v[0], v[1], {v[2], v[3], v[7]}});
  }
  return relations;
}

std::vector<Relation> ReadRelations(const std::string& path) {
  return ParseRelations(base::ReadInputFile(path, "relations file", 256ull << 20), path);
}

RelativePoseError CompareToRelations(const std::vector<Relation>& relations,
                                     const std::vector<double>& stamps_s,
                                     const std::vector<base::Pose2>& poses, double tolerance_s) {
  RelativePoseError result;
  result.relations = static_cast<int>(relations.size());
  // The poses by time (stable: the first of equal stamps first).
  std::vector<std::size_t> order(std::min(stamps_s.size(), poses.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return stamps_s[a] < stamps_s[b]; });
  const auto find = [&](double t) -> const base::Pose2* {
    const auto it = std::lower_bound(order.begin(), order.end(), t - tolerance_s,
                                     [&](std::size_t i, double v) { return stamps_s[i] < v; });
    if (it == order.end() || stamps_s[*it] > t + tolerance_s) return nullptr;
    return &poses[*it];
  };
  std::vector<double> translation, rotation;
  for (const Relation& r : relations) {
    const base::Pose2* a = find(r.t1_s);
    const base::Pose2* b = find(r.t2_s);
    if (a == nullptr || b == nullptr) continue;
    const base::Pose2 e = r.delta.Inverse().Compose(a->Inverse().Compose(*b));
    translation.push_back(std::hypot(e.x_m, e.y_m));
    rotation.push_back(std::abs(base::WrapAngle(e.yaw_rad)));
  }
  result.used = static_cast<int>(translation.size());
  result.translation_m = Stats(translation);
  result.rotation_rad = Stats(rotation);
  return result;
}

}  // namespace odolab::mapper
