#include "lidar_slam/sim/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/yaml_reader.h"
#include "lidar_slam/config/yaml_text.h"
#include "lidar_slam/io/time_parse.h"

namespace lidar_slam::sim {
namespace {

using yaml::line_of;
using Reader = yaml::YamlReader;

std::string render(bool v) { return v ? "true" : "false"; }
std::string render(int v) { return std::to_string(v); }
std::string render(double v) { return yaml::number_text(v); }
std::string render(const std::string& v) { return yaml::quoted(v); }

/// Writes a struct as block YAML in visit order; list items start with "- ".
class Writer {
 public:
  Writer(std::ostringstream& out, int indent, bool item = false)
      : out_(out), indent_(indent), item_pending_(item) {}

  template <class T>
  void field(const char* key, const T& value, const char* doc, double = 0, double = 0) {
    line(std::string(key) + ": " + render(value) + "  # " + doc);
  }
  void choice(const char* key, const std::string& value, const char* doc,
              const std::vector<std::string>&) {
    field(key, value, doc);
  }
  template <class S>
  void section(const char* key, S& sub, const char* doc) {
    line(std::string(key) + ":  # " + doc);
    Writer child(out_, indent_ + 2);
    visit(child, sub);
  }
  template <class S>
  void list(const char* key, std::vector<S>& items, const char* doc) {
    if (items.empty()) {
      line(std::string(key) + ": []  # " + doc);
      return;
    }
    line(std::string(key) + ":  # " + doc);
    for (S& item : items) {
      Writer child(out_, indent_ + 4, true);
      visit(child, item);
    }
  }

 private:
  void line(const std::string& text) {
    if (item_pending_) {
      out_ << std::string(static_cast<std::size_t>(indent_ - 2), ' ') << "- ";
      item_pending_ = false;
    } else {
      out_ << std::string(static_cast<std::size_t>(indent_), ' ');
    }
    out_ << text << "\n";
  }

  std::ostringstream& out_;
  int indent_;
  bool item_pending_;
};

// Each check names the keys it reads; the message points at the first the text gives.
void check_scenario(const Scenario& s, const std::string& name, const yaml::KeyLines& lines) {
  auto fail_at = [&](std::initializer_list<std::string> keys, const std::string& message) {
    throw_input_error(name, yaml::first_given_line(lines, keys), message);
  };
  if (s.path.waypoints.size() < 2) {
    fail_at({"path.waypoints", "path"}, "path.waypoints needs at least two points");
  }
  for (std::size_t i = 1; i < s.path.waypoints.size(); ++i) {
    const WaypointSpec& a = s.path.waypoints[i - 1];
    const WaypointSpec& b = s.path.waypoints[i];
    if (std::hypot(b.x - a.x, b.y - a.y) < 1e-6) {
      const std::string key = "path.waypoints[" + std::to_string(i) + "]";
      fail_at({key, "path.waypoints"}, key + " repeats the previous point");
    }
  }
  // The terrain grid spans the waypoints' bounding box plus the sensor's reach; refuse
  // sizes that would not fit in memory before any work is done.
  if (!s.terrain.slopes.empty() || !s.terrain.waves.empty() || s.terrain.road_width > 0.0) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const WaypointSpec& w : s.path.waypoints) {
      x0 = std::min(x0, w.x), x1 = std::max(x1, w.x);
      y0 = std::min(y0, w.y), y1 = std::max(y1, w.y);
    }
    const double margin = 2.0 * (s.sensor.max_range + 5.0);
    const double nodes =
        ((x1 - x0 + margin) / s.terrain.cell + 2.0) * ((y1 - y0 + margin) / s.terrain.cell + 2.0);
    if (nodes > 16e6) {
      fail_at({"terrain.cell", "terrain", "path.waypoints"},
              "the terrain grid would need " + std::to_string(static_cast<long long>(nodes)) +
                  " nodes (more than 16 million); raise terrain.cell or shorten the path");
    }
  }
  if (!(s.sensor.min_range < s.sensor.max_range)) {
    fail_at({"sensor.min_range", "sensor.max_range"},
            "sensor.min_range must be below sensor.max_range");
  }
  if (!parse_datetime_seconds(s.start_time)) {
    fail_at({"start_time"}, "start_time '" + s.start_time + "' is not 'YYYY-MM-DD HH:MM:SS[.fff]'");
  }
  auto check_stretches = [&](const std::vector<StretchSpec>& list, const std::string& key) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!(list[i].end > list[i].start)) {
        const std::string item = "gps." + key + "[" + std::to_string(i) + "]";
        fail_at({item, "gps." + key}, item + ": end must be after start");
      }
    }
  };
  check_stretches(s.gps.float_stretches, "float_stretches");
  check_stretches(s.gps.lost_stretches, "lost_stretches");
  for (std::size_t i = 0; i < s.objects.scatter.size(); ++i) {
    const ScatterSpec& sc = s.objects.scatter[i];
    const std::string item = "objects.scatter[" + std::to_string(i) + "]";
    if (!(sc.x1 > sc.x0 && sc.y1 > sc.y0)) {
      fail_at({item, "objects.scatter"}, item + ": need x1 > x0 and y1 > y0");
    }
    if (sc.size_max < sc.size_min) {
      fail_at({item + ".size_max", item}, item + ": size_max below size_min");
    }
  }
}

/// Line of root[keys...] (a key or a list index per step), or of the deepest node found.
std::int64_t line_at(const YAML::Node& root, const std::vector<std::string>& keys) {
  YAML::Node node = root;
  std::int64_t line = line_of(root);
  for (const std::string& key : keys) {
    // Looked up through a const node, which never adds a missing key to the tree.
    const YAML::Node& here = node;
    if (!here.IsSequence() && !here.IsMap()) break;
    const YAML::Node next =
        here.IsSequence() ? here[static_cast<std::size_t>(std::stoul(key))] : here[key];
    if (!next) break;
    node.reset(next);  // operator= would overwrite the node in the tree, not rebind it
    line = line_of(node);
  }
  return line;
}

// A route is tabulated every 2 ms (sim/path.cpp); past this many seconds of driving the
// table alone would need gigabytes, so such a scenario is refused before any work is done.
constexpr double kMaxDrivingSeconds = 1e5;

/// Seconds of driving a route can take at most: every leg at the slower of its two speeds,
/// and never below the 5 cm/s floor of sim/path.cpp (turns only shorten it; waits add no
/// table rows).
double driving_seconds_bound(const PathSpec& path) {
  auto speed = [&](const WaypointSpec& w) {
    return std::max(w.speed >= 0.0 ? w.speed : path.speed, 0.05);
  };
  double seconds = 0.0;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const WaypointSpec& a = path.waypoints[i - 1];
    const WaypointSpec& b = path.waypoints[i];
    seconds += std::hypot(b.x - a.x, b.y - a.y) / std::min(speed(a), speed(b));
  }
  return seconds;
}

void check_driving_time(const PathSpec& path, const std::string& where, const std::string& name,
                        std::int64_t line) {
  const double seconds = driving_seconds_bound(path);
  if (seconds > kMaxDrivingSeconds) {
    throw_input_error(name, line,
                      where + " may take up to " + std::to_string(static_cast<long long>(seconds)) +
                          " s of driving (more than 100000 s); raise its speeds or shorten it");
  }
}

/// A road user's route must make a Path (two distinct points at least); reported at the
/// line of the road user or of the offending waypoint.
void check_road_users(const Scenario& s, const YAML::Node& root, const std::string& name) {
  for (std::size_t i = 0; i < s.objects.road_users.size(); ++i) {
    const std::string index = std::to_string(i);
    const std::string where = "objects.road_users[" + index + "]";
    const std::vector<WaypointSpec>& wps = s.objects.road_users[i].path.waypoints;
    if (wps.size() < 2) {
      throw_input_error(name, line_at(root, {"objects", "road_users", index}),
                        where +
                            ".path.waypoints needs at least two points (a parked one faces "
                            "from the first to the second)");
    }
    for (std::size_t k = 1; k < wps.size(); ++k) {
      if (std::hypot(wps[k].x - wps[k - 1].x, wps[k].y - wps[k - 1].y) < 1e-6) {
        const std::string wk = std::to_string(k);
        throw_input_error(name,
                          line_at(root, {"objects", "road_users", index, "path", "waypoints", wk}),
                          where + ".path.waypoints[" + wk + "] repeats the previous point");
      }
    }
    check_driving_time(s.objects.road_users[i].path, where + ".path", name,
                       line_at(root, {"objects", "road_users", index, "path"}));
  }
  if (s.objects.road_users.size() > 65535) {
    throw_input_error(name, line_at(root, {"objects", "road_users"}),
                      "more than 65535 road users (the label's instance id has 16 bits)");
  }
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& name) {
  const YAML::Node root = yaml::parse_document(yaml_text, name);
  Scenario scenario;
  if (!root || root.IsNull() || !root.IsMap()) {
    throw_input_error(name, root ? line_of(root) : 1, "a scenario must be a map of sections");
  }
  Reader reader(root, name, "");
  visit(reader, scenario);
  reader.reject_unknown();
  check_scenario(scenario, name, yaml::key_lines(root));
  check_driving_time(scenario.path, "path", name, line_at(root, {"path"}));
  check_road_users(scenario, root, name);
  return scenario;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(yaml::read_file_text(path, "scenario file"), path);
}

std::string dump_scenario(const Scenario& scenario) {
  std::ostringstream out;
  out << "# lidar_slam simulator scenario, resolved: every key with the value used.\n";
  Writer writer(out, 0);
  Scenario copy = scenario;
  visit(writer, copy);
  return out.str();
}

double start_epoch(const Scenario& scenario) {
  return parse_datetime_seconds(scenario.start_time).value_or(0.0);
}

}  // namespace lidar_slam::sim
