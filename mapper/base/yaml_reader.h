// YamlValue: strict, line-aware reading of YAML input files (worlds, robots, scenarios, map
// YAML). Every accessor either returns a checked value or throws InputError naming the file, the
// line and the dotted key path ("obstacles[2].radius"). Unknown keys are errors, so a typo never
// falls back silently to a default.
#ifndef ODOLAB_MAPPER_BASE_YAML_READER_H_
#define ODOLAB_MAPPER_BASE_YAML_READER_H_

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "mapper/base/input_error.h"

namespace odolab::base {

class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string file, std::string key, int fallback_line = 0);

  // Parses 'path' (throws InputError if it is missing, unreadable or not valid YAML).
  static YamlValue LoadFile(const std::string& path);
  // Parses 'text'; messages name 'file_label' as the file.
  static YamlValue LoadString(const std::string& text, const std::string& file_label);

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  // 1-based line of this value, or of its parent mapping when the value is absent.
  int line() const;

  // Throws InputError for this value with 'message'.
  [[noreturn]] void Fail(const std::string& message) const;

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }

  // Requires a mapping whose keys all appear in 'allowed' and appear once.
  void RequireMap(std::initializer_list<std::string_view> allowed) const;
  bool Has(std::string_view key) const;
  // The child 'key' of a mapping (it may be absent: see Has and the *Or accessors).
  YamlValue operator[](std::string_view key) const;
  // Requires a sequence; returns its elements.
  std::vector<YamlValue> Elements() const;
  // Requires a sequence of at most 'at_most' elements (else fails with "N ITEMS; at most M",
  // before building any); returns its elements. A resource limit stated as bad input.
  std::vector<YamlValue> Elements(std::size_t at_most, std::string_view items) const;

  // Scalars. Numbers must be finite.
  double Double() const;
  double DoubleOr(std::string_view key, double fallback) const;
  std::int64_t Int() const;
  bool Bool() const;
  std::string String() const;
  // A sequence of exactly N finite numbers, e.g. [x, y] or [x, y, yaw].
  template <std::size_t N>
  std::array<double, N> Numbers() const {
    const std::vector<double> values = NumberList();
    if (values.size() != N) {
      Fail("expected a list of " + std::to_string(N) + " numbers, got " +
           std::to_string(values.size()));
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = values[i];
    return out;
  }
  std::vector<double> NumberList() const;
  // A point [x, y] of finite numbers.
  Eigen::Vector2d Point2() const {
    const auto xy = Numbers<2>();
    return {xy[0], xy[1]};
  }

  // Range checks that fail with the value in the message.
  double Positive() const;     // > 0
  double NonNegative() const;  // >= 0

 private:
  YAML::Node node_;
  std::string file_;
  std::string key_;
  int fallback_line_;
};

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_YAML_READER_H_
