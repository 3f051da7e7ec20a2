#pragma once
// Strict reading of YAML nodes with messages that name file, line and field (internal).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "wpg/config/yaml_config.h"

namespace wpg::config::detail {

/// A node together with where it is: the file and the field path ("steps[2].duration").
class Field {
 public:
  Field(YAML::Node node, std::string source, std::string path)
      : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }

  /// "file:line:column: path: message" (line and column 1-based, where the node is known).
  [[noreturn]] void fail(const std::string& message) const {
    std::ostringstream s;
    s << source_;
    const YAML::Mark mark = node_.Mark();
    if (mark.line >= 0) s << ":" << mark.line + 1 << ":" << mark.column + 1;
    s << ": " << (path_.empty() ? "(top level)" : path_) << ": " << message;
    throw ConfigError(s.str());
  }

  /// The map entry `key`; a missing entry is an error naming the key.
  Field operator[](const std::string& key) const {
    requireMap();
    const YAML::Node child = node_[key];
    const std::string path = path_.empty() ? key : path_ + "." + key;
    if (!child) fail("missing field '" + key + "'");
    return Field(child, source_, path);
  }
  bool has(const std::string& key) const {
    requireMap();
    return static_cast<bool>(node_[key]);
  }

  /// Every key of this map must be one of `allowed`.
  void onlyKeys(const std::set<std::string>& allowed) const {
    requireMap();
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) Field(entry.first, source_, path_).fail("a key that is not a text");
      const std::string key = entry.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        Field(entry.first, source_, path_.empty() ? key : path_ + "." + key)
            .fail("unknown field '" + key + "' (expected one of: " + list + ")");
      }
    }
  }

  std::vector<Field> items() const {
    if (!node_.IsSequence()) fail("expected a list");
    std::vector<Field> result;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      result.emplace_back(node_[i], source_, path_ + "[" + std::to_string(i) + "]");
    }
    return result;
  }

  /// A finite number within [min, max]; `unit` goes into messages.
  double number(const std::string& unit, double min = -INFINITY, double max = INFINITY) const {
    if (!node_.IsScalar()) fail("expected a number [" + unit + "]");
    double value = 0.0;
    try {
      value = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number [" + unit + "], got '" + node_.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail("expected a finite number [" + unit + "], got '" + node_.Scalar() + "'");
    if (std::fpclassify(value) == FP_SUBNORMAL) {
      fail("expected a number [" + unit + "], got '" + node_.Scalar() + "', too small to compute with (subnormal)");
    }
    if (value < min || value > max) {
      std::ostringstream s;
      s << "expected a number in [" << min << ", " << max << "] [" << unit << "], got " << node_.Scalar();
      fail(s.str());
    }
    return value;
  }
  /// A finite number > 0.
  double positive(const std::string& unit) const {
    const double value = number(unit);
    if (!(value > 0.0)) fail("expected a number > 0 [" + unit + "], got " + node_.Scalar());
    return value;
  }
  std::string text() const {
    if (!node_.IsScalar()) fail("expected a text");
    return node_.Scalar();
  }
  /// One of `choices`.
  std::string choice(const std::set<std::string>& choices) const {
    const std::string value = text();
    if (!choices.count(value)) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      fail("expected one of " + list + ", got '" + value + "'");
    }
    return value;
  }
  /// A list of exactly n numbers.
  std::vector<double> numbers(std::size_t n, const std::string& unit) const {
    const auto list = items();
    if (list.size() != n) fail("expected a list of " + std::to_string(n) + " numbers [" + unit + "]");
    std::vector<double> values;
    for (const auto& item : list) values.push_back(item.number(unit));
    return values;
  }

 private:
  void requireMap() const {
    if (!node_.IsMap()) fail("expected a map of fields");
  }

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

/// Parses `text` and checks its `format` field; YAML syntax errors become ConfigErrors.
inline Field parseDocument(const std::string& text, const std::string& source, const std::string& format) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream s;
    s << source << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": YAML syntax error: " << e.msg;
    throw ConfigError(s.str());
  }
  const Field top(root, source, "");
  if (!root.IsMap()) top.fail("expected a map of fields (is the file empty?)");
  const std::string version = top["format"].text();
  if (version != format) top["format"].fail("expected '" + format + "', got '" + version + "'");
  return top;
}

/// The whole file as text; a missing or unreadable file is a ConfigError.
std::string readFile(const std::string& path);

}  // namespace wpg::config::detail
