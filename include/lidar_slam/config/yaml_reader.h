#pragma once
// Reads a YAML map into an options struct through the struct's `visit` field list (see
// field.h), shared by the config loader and the simulator's scenario loader. Unknown keys,
// wrong types and out-of-range values are input errors naming the key, the file and the line,
// so a typo never passes silently.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "lidar_slam/common/error.h"

namespace lidar_slam::yaml {

// yaml-cpp marks are 0-based; editors count lines from 1.
inline std::int64_t line_of(const YAML::Node& node) { return node.Mark().line + 1; }

/// Line of every key and list item a document gives, by dotted path ("sensor.min_range",
/// "path.waypoints[2]", "path.waypoints[2].x"): the cross-field checks run on the parsed
/// struct, and this names the line of a key they reject.
using KeyLines = std::map<std::string, std::int64_t>;

inline void collect_key_lines(const YAML::Node& node, const std::string& prefix, KeyLines& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;
      const std::string key = prefix + kv.first.Scalar();
      out.emplace(key, line_of(kv.first));
      collect_key_lines(kv.second, key + ".", out);
    }
  } else if (node.IsSequence() && !prefix.empty()) {
    const std::string list = prefix.substr(0, prefix.size() - 1);
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item = list + "[" + std::to_string(i) + "]";
      out.emplace(item, line_of(node[i]));
      collect_key_lines(node[i], item + ".", out);
    }
  }
}

inline KeyLines key_lines(const YAML::Node& root) {
  KeyLines out;
  if (root) collect_key_lines(root, "", out);
  return out;
}

/// The line of the first of `keys` the text gives, -1 when it gives none (all defaults).
inline std::int64_t first_given_line(const KeyLines& lines,
                                     std::initializer_list<std::string> keys) {
  for (const std::string& key : keys) {
    const auto it = lines.find(key);
    if (it != lines.end()) return it->second;
  }
  return -1;
}

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean";
  if constexpr (std::is_same_v<T, int>) return "an integer";
  if constexpr (std::is_same_v<T, double>) return "a number";
  if constexpr (std::is_same_v<T, std::string>) return "a string";
  return "a list of numbers";
}

/// Reads one YAML map into a struct through its visit function and rejects keys the struct
/// does not list, so a misspelt key fails with its line instead of keeping a default.
class YamlReader {
 public:
  YamlReader(const YAML::Node& map, std::string file, std::string prefix)
      : map_(map), file_(std::move(file)), prefix_(std::move(prefix)) {}

  template <class T>
  void field(const char* key, T& value, const char* /*doc*/, double min = -1e300,
             double max = 1e300) {
    const YAML::Node node = take(key);
    if (!node) return;
    if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (!node.IsSequence()) fail(node, "'" + prefix_ + key + "' must be a list of numbers");
      std::vector<double> out;
      for (const auto& item : node) out.push_back(scalar<double>(item, prefix_ + key + "[]"));
      value = out;
      return;
    } else {
      value = scalar<T>(node, prefix_ + key);
    }
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (static_cast<double>(value) < min || static_cast<double>(value) > max) {
        std::ostringstream msg;
        msg << "'" << prefix_ << key << "' = " << value << " is out of range [" << min << ", "
            << max << "]";
        fail(node, msg.str());
      }
    }
  }

  /// A field that may also be `auto`, stored as the type's "not given" value: 0 for a count,
  /// NaN for a number, an empty list.
  template <class T>
  void auto_field(const char* key, T& value, const char* doc, double min = -1e300,
                  double max = 1e300) {
    const YAML::Node node = map_[key];
    if (node && node.IsScalar() && node.Scalar() == "auto") {
      seen_.insert(key);
      if constexpr (std::is_same_v<T, int>) value = 0;
      if constexpr (std::is_same_v<T, double>) value = std::numeric_limits<double>::quiet_NaN();
      if constexpr (std::is_same_v<T, std::vector<double>>) value.clear();
      return;
    }
    field(key, value, doc, min, max);
  }

  void choice(const char* key, std::string& value, const char* doc,
              const std::vector<std::string>& names) {
    const YAML::Node node = take(key);
    if (!node) return;
    const std::string text = scalar<std::string>(node, prefix_ + key);
    if (std::find(names.begin(), names.end(), text) == names.end()) {
      fail(node, "'" + prefix_ + key + "' = '" + text + "' is not one of: " + doc);
    }
    value = text;
  }

  template <class S>
  void section(const char* key, S& sub, const char* /*doc*/) {
    const YAML::Node node = take(key);
    if (!node || node.IsNull()) return;
    read_map(node, prefix_ + key + ".", sub);
  }

  template <class S>
  void list(const char* key, std::vector<S>& items, const char* /*doc*/) {
    const YAML::Node node = take(key);
    if (!node || node.IsNull()) return;
    if (!node.IsSequence()) fail(node, "'" + prefix_ + key + "' must be a list");
    items.clear();
    for (std::size_t i = 0; i < node.size(); ++i) {
      S item;
      read_map(node[i], prefix_ + key + "[" + std::to_string(i) + "].", item);
      items.push_back(item);
    }
  }

  /// Also rejects a key given twice: YAML forbids it, yet the parser keeps one of the values
  /// silently, so an edited copy of a resolved config would run with the old value.
  void reject_unknown() const {
    std::map<std::string, std::int64_t> first_line;
    for (const auto& kv : map_) {
      // A flow map or list used as a key ("{a: 1}: 2") has no name to compare or print.
      if (!kv.first.IsScalar()) fail(kv.first, "keys in '" + prefix_ + "' must be plain names");
      const std::string key = kv.first.as<std::string>();
      if (!seen_.count(key)) fail(kv.first, "unknown key '" + prefix_ + key + "'");
      const auto [earlier, first] = first_line.emplace(key, line_of(kv.first));
      if (!first) {
        fail(kv.first, "key '" + prefix_ + key + "' is given twice (first at line " +
                           std::to_string(earlier->second) + ")");
      }
    }
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw_input_error(file_, line_of(node), message);
  }

 private:
  YAML::Node take(const char* key) {
    YAML::Node node = map_[key];
    if (node) seen_.insert(key);
    return node;
  }

  template <class S>
  void read_map(const YAML::Node& node, const std::string& prefix, S& sub) const {
    if (!node.IsMap()) {
      fail(node, "'" + prefix.substr(0, prefix.size() - 1) + "' must be a map of keys");
    }
    YamlReader child(node, file_, prefix);
    visit(child, sub);
    child.reject_unknown();
  }

  template <class T>
  T scalar(const YAML::Node& node, const std::string& name) const {
    if (!node.IsScalar()) fail(node, "'" + name + "' must be " + type_name<T>());
    try {
      if constexpr (std::is_same_v<T, int>) {
        // Strict: 2.5 is not an integer.
        const std::string& text = node.Scalar();
        long long parsed = 0;
        auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
        if (ec != std::errc() || ptr != text.data() + text.size() || parsed < INT32_MIN ||
            parsed > INT32_MAX) {
          throw YAML::BadConversion(node.Mark());
        }
        return static_cast<int>(parsed);
      } else {
        return node.as<T>();
      }
    } catch (const YAML::BadConversion&) {
      fail(node, "'" + name + "' must be " + type_name<T>() + ", got '" + node.Scalar() + "'");
    }
  }

  YAML::Node map_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> seen_;
};

}  // namespace lidar_slam::yaml
