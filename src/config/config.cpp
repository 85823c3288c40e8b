#include "lidar_slam/config/config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/backend_preset.h"
#include "lidar_slam/config/yaml_reader.h"
#include "lidar_slam/config/yaml_text.h"

namespace lidar_slam {
namespace {

using yaml::KeyLines;
using yaml::line_of;
using yaml::number_text;
using yaml::YamlReader;

/// Per preset key ("mapping.ground_weight"), how the resolved config shows it: filled by the
/// preset (written commented out, so that a changed `backend:` fills it again) or given.
using KeyNotes = std::map<std::string, std::string>;

/// Writes the resolved config as commented YAML, in the order the visit functions list.
class YamlWriter {
 public:
  YamlWriter(std::ostringstream& out, const KeyNotes& filled, int indent = 0,
             std::string prefix = "")
      : out_(out), filled_(filled), indent_(indent), prefix_(std::move(prefix)) {}

  template <class T>
  void field(const char* key, const T& value, const char* doc, double = 0, double = 0) {
    const auto note = filled_.find(prefix_ + key);
    if (note == filled_.end()) {
      pad() << key << ": " << render(value) << "  # " << doc << "\n";
    } else {
      pad() << "# " << key << ": " << render(value) << "  # " << doc << " [" << note->second
            << "]\n";
    }
  }

  void choice(const char* key, const std::string& value, const char* doc,
              const std::vector<std::string>& /*names*/) {
    field(key, value, doc);
  }

  /// `auto` for the "not given" value (see YamlReader::auto_field).
  template <class T>
  void auto_field(const char* key, const T& value, const char* doc, double = 0, double = 0) {
    bool is_auto = false;
    if constexpr (std::is_same_v<T, int>) is_auto = value == 0;
    if constexpr (std::is_same_v<T, double>) is_auto = std::isnan(value);
    if constexpr (std::is_same_v<T, std::vector<double>>) is_auto = value.empty();
    if (is_auto) {
      pad() << key << ": auto  # " << doc << "\n";
    } else {
      field(key, value, doc);
    }
  }

  template <class S>
  void section(const char* key, S& sub, const char* doc) {
    pad() << key << ":  # " << doc << "\n";
    YamlWriter child(out_, filled_, indent_ + 2, prefix_ + key + ".");
    visit(child, sub);
  }

 private:
  std::ostringstream& pad() {
    out_ << std::string(static_cast<std::size_t>(indent_), ' ');
    return out_;
  }
  static std::string render(bool v) { return v ? "true" : "false"; }
  static std::string render(int v) { return std::to_string(v); }
  static std::string render(double v) { return number_text(v); }
  static std::string render(const std::string& v) { return yaml::quoted(v); }
  static std::string render(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number_text(v[i]);
    return s + "]";
  }

  std::ostringstream& out_;
  const KeyNotes& filled_;
  int indent_;
  std::string prefix_;
};

/// The preset keys the config's own text sets: only those win over the preset.
std::set<std::string> given_backend_keys(const YAML::Node& root) {
  std::set<std::string> given;
  for (const char* section : {"odometry", "mapping"}) {
    const YAML::Node node = root[section];
    if (!node || !node.IsMap()) continue;
    for (const auto& kv : node) {
      const std::string key = std::string(section) + "." + kv.first.Scalar();
      if (backend_preset_keys().count(key)) given.insert(key);
    }
  }
  return given;
}

KeyNotes filled_by_preset(const Config& config) {
  KeyNotes notes;
  for (const std::string& key : backend_preset_keys()) {
    if (!backend_key_given(config, key)) notes[key] = "backend preset " + config.backend;
  }
  return notes;
}

/// The string keys that name one of a few choices (the ones `choice` does not read).
template <class Fail>
void validate_choices(const Config& c, const Fail& fail) {
  const std::set<std::string> losses{"none", "huber", "cauchy", "geman_mcclure"};
  for (const auto& [key, loss] : {std::pair{std::string("mapping"), c.mapping.robust_loss},
                                  std::pair{std::string("odometry"), c.odometry.robust_loss}}) {
    if (!losses.count(loss)) {
      fail({key + ".robust_loss"},
           key + ".robust_loss '" + loss + "' is not one of none, huber, cauchy, geman_mcclure");
    }
  }
  for (const auto& [key, solver] : {std::pair{std::string("mapping"), c.mapping.solver},
                                    std::pair{std::string("odometry"), c.odometry.solver}}) {
    if (solver != "ceres" && solver != "normal_equations") {
      fail({key + ".solver"},
           key + ".solver '" + solver + "' is not one of ceres, normal_equations");
    }
  }
  const std::set<std::string> aligns{"auto", "origin", "start-attitude", "first-metres", "se3",
                                     "sim3", "none"};
  if (!aligns.count(c.eval.align)) {
    fail({"eval.align"},
         "eval.align '" + c.eval.align +
             "' is not one of auto, origin, start-attitude, first-metres, se3, sim3, none");
  }
  if (c.eval.reference != "ins" && c.eval.reference != "gps") {
    fail({"eval.reference"}, "eval.reference '" + c.eval.reference + "' is not one of ins, gps");
  }
  const std::set<std::string> fixes{"none", "single", "dgps", "float", "fixed"};
  if (!fixes.count(c.eval.min_fix)) {
    fail({"eval.min_fix"},
         "eval.min_fix '" + c.eval.min_fix + "' is not one of none, single, dgps, float, fixed");
  }
}

/// validate_config, at the line `lines` gives for the first key a failed check reads (or with
/// no line when the text left those keys out).
void validate_config_at(const Config& c, const std::string& name, const KeyLines& lines) {
  // Each check names the keys it reads; the message points at the first the text gives.
  auto fail = [&](std::initializer_list<std::string> keys, const std::string& message) {
    throw_input_error(name, yaml::first_given_line(lines, keys), message);
  };
  const auto& s = c.sensor;
  if (std::isnan(s.elevation_bottom_deg) != std::isnan(s.elevation_resolution_deg)) {
    fail({"sensor.elevation_bottom_deg", "sensor.elevation_resolution_deg"},
         "sensor.elevation_bottom_deg and sensor.elevation_resolution_deg go together: give "
         "both (a linear table) or neither (auto)");
  }
  if (!s.elevation_table_deg.empty()) {
    if (s.rows != SensorOptions::kAuto &&
        static_cast<int>(s.elevation_table_deg.size()) != s.rows) {
      fail({"sensor.elevation_table_deg", "sensor.rows"},
           "sensor.elevation_table_deg has " + std::to_string(s.elevation_table_deg.size()) +
               " entries but sensor.rows is " + std::to_string(s.rows));
    }
    for (std::size_t i = 1; i < s.elevation_table_deg.size(); ++i) {
      if (!(s.elevation_table_deg[i] > s.elevation_table_deg[i - 1])) {
        fail(
            {"sensor.elevation_table_deg[" + std::to_string(i) + "]", "sensor.elevation_table_deg"},
            "sensor.elevation_table_deg must increase (row " + std::to_string(i) + ")");
      }
    }
  }
  if (!(s.min_range < s.max_range)) {
    fail({"sensor.min_range", "sensor.max_range"},
         "sensor.min_range must be below sensor.max_range");
  }
  const std::set<std::string> methods{"lego", "refined", "gpf"};
  if (!methods.count(c.ground.method)) {
    fail({"ground.method"},
         "ground.method '" + c.ground.method + "' is not one of lego, refined, gpf");
  }
  if (s.rows != SensorOptions::kAuto && c.ground.lego.ground_scan_index >= s.rows) {
    fail({"ground.lego.ground_scan_index", "sensor.rows"},
         "ground.lego.ground_scan_index must be below sensor.rows");
  }
  validate_choices(c, fail);
}

}  // namespace

void validate_config(const Config& c, const std::string& name) { validate_config_at(c, name, {}); }

Config parse_config(const std::string& yaml_text, const std::string& name) {
  const YAML::Node root = yaml::parse_document(yaml_text, name);
  Config config;
  if (root && !root.IsNull()) {
    if (!root.IsMap()) throw_input_error(name, line_of(root), "a config must be a map of sections");
    YamlReader reader(root, name, "");
    visit(reader, config);
    reader.reject_unknown();
    // The keys the text left out still hold lidar_slam's values (the defaults): the preset
    // named in the text fills them.
    config.backend_given = given_backend_keys(root);
    const std::string backend = config.backend;
    config.backend = "lidar_slam";
    config = with_backend(config, backend);
  }
  validate_config_at(config, name, yaml::key_lines(root));
  return config;
}

Config load_config(const std::string& path) {
  return parse_config(yaml::read_file_text(path, "config file"), path);
}

std::string dump_config(const Config& config) {
  std::ostringstream out;
  out << "# lidar_slam resolved configuration: every key with the value used (the keys a back-end\n"
         "# preset filled are commented out, so that another backend: fills them again).\n";
  const KeyNotes filled = filled_by_preset(config);
  YamlWriter writer(out, filled);
  Config copy = config;
  visit(writer, copy);
  return out.str();
}

}  // namespace lidar_slam
