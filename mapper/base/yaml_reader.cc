#include "mapper/base/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "mapper/base/input_file.h"

namespace odolab::base {

YamlValue::YamlValue(YAML::Node node, std::string file, std::string key, int fallback_line)
    : node_(std::move(node)),
      file_(std::move(file)),
      key_(std::move(key)),
      fallback_line_(fallback_line) {}

YamlValue YamlValue::LoadFile(const std::string& path) {
  return LoadString(ReadInputFile(path, "file"), path);
}

YamlValue YamlValue::LoadString(const std::string& text, const std::string& file_label) {
  // YAML is Unicode (YAML 1.2, 5.2), and its strings go on into JSON outputs: bytes that are not
  // UTF-8 are bad input here, before anything is written.
  if (const auto bad = FindNonUtf8(text))
    throw InputError(file_label, bad->line, "", bad->Describe());
  try {
    YAML::Node root = YAML::Load(text);
    return YamlValue(root, file_label, "", 1);
  } catch (const YAML::Exception& e) {
    throw InputError(file_label, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                     "invalid YAML: " + e.msg);
  }
}

int YamlValue::line() const {
  if (node_.IsDefined() && !node_.Mark().is_null()) return node_.Mark().line + 1;
  return fallback_line_;
}

void YamlValue::Fail(const std::string& message) const {
  throw InputError(file_, line(), key_, message);
}

void YamlValue::RequireMap(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsDefined() || node_.IsNull()) Fail("missing (expected a mapping)");
  if (!node_.IsMap()) Fail("expected a mapping of keys to values");
  std::set<std::string> seen;
  for (const auto& item : node_) {
    const YAML::Node& key_node = item.first;
    const int key_line = key_node.Mark().is_null() ? line() : key_node.Mark().line + 1;
    if (!key_node.IsScalar()) throw InputError(file_, key_line, key_, "keys must be plain names");
    const std::string name = key_node.as<std::string>();
    const std::string path = key_.empty() ? name : key_ + "." + name;
    bool known = false;
    for (std::string_view candidate : allowed) known = known || candidate == name;
    if (!known) {
      std::string list;
      for (std::string_view candidate : allowed) {
        list += list.empty() ? "" : ", ";
        list += candidate;
      }
      throw InputError(file_, key_line, path, "unknown key (allowed here: " + list + ")");
    }
    if (!seen.insert(name).second) throw InputError(file_, key_line, path, "duplicate key");
  }
}

bool YamlValue::Has(std::string_view key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node child = node_[std::string(key)];
  return child.IsDefined() && !child.IsNull();
}

YamlValue YamlValue::operator[](std::string_view key) const {
  const std::string name(key);
  const std::string path = key_.empty() ? name : key_ + "." + name;
  if (!node_.IsMap()) return YamlValue(YAML::Node(YAML::NodeType::Undefined), file_, path, line());
  // A const lookup never inserts into the tree.
  const YAML::Node& self = node_;
  return YamlValue(self[name], file_, path, line());
}

std::vector<YamlValue> YamlValue::Elements() const {
  if (!node_.IsDefined() || node_.IsNull()) Fail("missing (expected a list)");
  if (!node_.IsSequence()) Fail("expected a list");
  std::vector<YamlValue> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, key_ + "[" + std::to_string(i) + "]", line());
  }
  return out;
}

std::vector<YamlValue> YamlValue::Elements(std::size_t at_most, std::string_view items) const {
  if (node_.IsDefined() && node_.IsSequence() && node_.size() > at_most) {
    Fail(std::to_string(node_.size()) + " " + std::string(items) + "; at most " +
         std::to_string(at_most));
  }
  return Elements();
}

double YamlValue::Double() const {
  if (!node_.IsDefined() || node_.IsNull()) Fail("missing (expected a number)");
  if (!node_.IsScalar()) Fail("expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) {
    Fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(value)) Fail("must be a finite number, got '" + node_.Scalar() + "'");
  return value;
}

double YamlValue::DoubleOr(std::string_view key, double fallback) const {
  return Has(key) ? (*this)[key].Double() : fallback;
}

std::int64_t YamlValue::Int() const {
  if (!node_.IsDefined() || node_.IsNull()) Fail("missing (expected an integer)");
  if (!node_.IsScalar()) Fail("expected an integer");
  std::int64_t value = 0;
  if (!YAML::convert<std::int64_t>::decode(node_, value)) {
    Fail("expected an integer, got '" + node_.Scalar() + "'");
  }
  return value;
}

bool YamlValue::Bool() const {
  if (!node_.IsDefined() || node_.IsNull()) Fail("missing (expected true or false)");
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    Fail("expected true or false");
  }
  return value;
}

std::string YamlValue::String() const {
  if (!node_.IsDefined() || node_.IsNull()) Fail("missing (expected a string)");
  if (!node_.IsScalar()) Fail("expected a string");
  return node_.Scalar();
}

std::vector<double> YamlValue::NumberList() const {
  std::vector<double> out;
  for (const YamlValue& element : Elements()) out.push_back(element.Double());
  return out;
}

double YamlValue::Positive() const {
  const double value = Double();
  if (!(value > 0.0)) Fail("must be > 0, got " + node_.Scalar());
  return value;
}

double YamlValue::NonNegative() const {
  const double value = Double();
  if (!(value >= 0.0)) Fail("must be >= 0, got " + node_.Scalar());
  return value;
}

}  // namespace odolab::base
