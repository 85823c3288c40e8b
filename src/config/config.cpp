#include "lidar_slam/config/config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>
#include <vector>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

// yaml-cpp marks are 0-based; people count lines from 1.
std::int64_t line_of(const YAML::Node& node) { return node.Mark().line + 1; }

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean";
  if constexpr (std::is_same_v<T, int>) return "an integer";
  if constexpr (std::is_same_v<T, double>) return "a number";
  if constexpr (std::is_same_v<T, std::string>) return "a string";
  return "a list of numbers";
}

/// Reads the fields of one YAML map into an options struct, rejecting anything it does not
/// know, so a misspelt key fails loudly instead of silently keeping its default.
class YamlReader {
 public:
  YamlReader(const YAML::Node& map, std::string file, std::string prefix)
      : map_(map), file_(std::move(file)), prefix_(std::move(prefix)) {}

  template <class T>
  void field(const char* key, T& value, const char* /*doc*/, double min = -1e300,
             double max = 1e300) {
    YAML::Node node = map_[key];
    if (!node) return;
    seen_.insert(key);
    const std::string name = prefix_ + key;
    if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (!node.IsSequence()) fail(node, "'" + name + "' must be a list of numbers");
      std::vector<double> out;
      for (const auto& item : node) out.push_back(scalar<double>(item, name + "[]"));
      value = out;
    } else {
      value = scalar<T>(node, name);
      if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
        if (static_cast<double>(value) < min || static_cast<double>(value) > max) {
          std::ostringstream msg;
          msg << "'" << name << "' = " << value << " is out of range [" << min << ", " << max
              << "]";
          fail(node, msg.str());
        }
      }
    }
  }

  template <class S>
  void section(const char* key, S& sub, const char* /*doc*/) {
    YAML::Node node = map_[key];
    if (!node) return;
    seen_.insert(key);
    if (node.IsNull()) return;
    if (!node.IsMap()) fail(node, "'" + prefix_ + key + "' must be a map of keys");
    YamlReader child(node, file_, prefix_ + key + ".");
    visit(child, sub);
    child.reject_unknown();
  }

  void reject_unknown() const {
    for (const auto& kv : map_) {
      // A flow map or list used as a key ("{a: 1}: 2") has no name to compare or print.
      if (!kv.first.IsScalar()) fail(kv.first, "keys in '" + prefix_ + "' must be plain names");
      const std::string key = kv.first.as<std::string>();
      if (!seen_.count(key)) fail(kv.first, "unknown key '" + prefix_ + key + "'");
    }
  }

 private:
  template <class T>
  T scalar(const YAML::Node& node, const std::string& name) const {
    if (!node.IsScalar()) fail(node, "'" + name + "' must be " + type_name<T>());
    try {
      if constexpr (std::is_same_v<T, int>) {
        // yaml-cpp would accept 2.5 as int 2 on some versions; be strict.
        const std::string text = node.Scalar();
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

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw_input_error(file_, line_of(node), message);
  }

  YAML::Node map_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> seen_;
};

std::string format_number(double value) {
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, ptr);
  // Keep numbers recognisable as floats so a reader sees 1.0, not 1.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// Writes the resolved config as commented YAML, in the order the visit functions list.
class YamlWriter {
 public:
  explicit YamlWriter(std::ostringstream& out, int indent = 0) : out_(out), indent_(indent) {}

  template <class T>
  void field(const char* key, const T& value, const char* doc, double = 0, double = 0) {
    pad() << key << ": " << render(value) << "  # " << doc << "\n";
  }

  template <class S>
  void section(const char* key, S& sub, const char* doc) {
    pad() << key << ":  # " << doc << "\n";
    YamlWriter child(out_, indent_ + 2);
    visit(child, sub);
  }

 private:
  std::ostringstream& pad() {
    out_ << std::string(static_cast<std::size_t>(indent_), ' ');
    return out_;
  }
  static std::string render(bool v) { return v ? "true" : "false"; }
  static std::string render(int v) { return std::to_string(v); }
  static std::string render(double v) { return format_number(v); }
  static std::string render(const std::string& v) { return quote(v); }
  static std::string render(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
    return s + "]";
  }

  std::ostringstream& out_;
  int indent_;
};

}  // namespace

void validate_config(const Config& c, const std::string& name) {
  auto fail = [&](const std::string& message) { throw_input_error(name, -1, message); };
  const auto& s = c.sensor;
  if (!s.elevation_table_deg.empty()) {
    if (static_cast<int>(s.elevation_table_deg.size()) != s.rows) {
      fail("sensor.elevation_table_deg has " + std::to_string(s.elevation_table_deg.size()) +
           " entries but sensor.rows is " + std::to_string(s.rows));
    }
    for (std::size_t i = 1; i < s.elevation_table_deg.size(); ++i) {
      if (!(s.elevation_table_deg[i] > s.elevation_table_deg[i - 1])) {
        fail("sensor.elevation_table_deg must increase (row " + std::to_string(i) + ")");
      }
    }
  }
  if (!(s.min_range < s.max_range)) fail("sensor.min_range must be below sensor.max_range");
  const std::set<std::string> methods{"lego", "refined", "gpf"};
  if (!methods.count(c.ground.method)) {
    fail("ground.method '" + c.ground.method + "' is not one of lego, refined, gpf");
  }
  if (c.ground.lego.ground_scan_index >= s.rows) {
    fail("ground.lego.ground_scan_index must be below sensor.rows");
  }
  const std::set<std::string> losses{"none", "huber", "cauchy"};
  if (!losses.count(c.odometry.robust_loss)) {
    fail("odometry.robust_loss '" + c.odometry.robust_loss + "' is not one of none, huber, cauchy");
  }
  const std::set<std::string> aligns{"auto", "origin", "first-metres", "se3", "sim3"};
  if (!aligns.count(c.eval.align)) {
    fail("eval.align '" + c.eval.align + "' is not one of auto, origin, first-metres, se3, sim3");
  }
  if (c.eval.reference != "ins" && c.eval.reference != "gps") {
    fail("eval.reference '" + c.eval.reference + "' is not one of ins, gps");
  }
  const std::set<std::string> fixes{"none", "single", "dgps", "float", "fixed"};
  if (!fixes.count(c.eval.min_fix)) {
    fail("eval.min_fix '" + c.eval.min_fix + "' is not one of none, single, dgps, float, fixed");
  }
}

Config parse_config(const std::string& yaml_text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw_input_error(name, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  Config config;
  if (root && !root.IsNull()) {
    if (!root.IsMap()) throw_input_error(name, line_of(root), "a config must be a map of sections");
    YamlReader reader(root, name, "");
    visit(reader, config);
    reader.reject_unknown();
  }
  validate_config(config, name);
  return config;
}

Config load_config(const std::string& path) {
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) throw_input_error(path, -1, "cannot open config file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), path);
}

std::string dump_config(const Config& config) {
  std::ostringstream out;
  out << "# lidar_slam resolved configuration: every key with the value used.\n";
  YamlWriter writer(out);
  Config copy = config;
  visit(writer, copy);
  return out.str();
}

}  // namespace lidar_slam
