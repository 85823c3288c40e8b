#pragma once
// The whole resolved configuration of one run, and its YAML load/dump.
#include <set>
#include <string>

#include "lidar_slam/config/backend_options.h"
#include "lidar_slam/config/eval_options.h"
#include "lidar_slam/config/frontend_options.h"
#include "lidar_slam/config/sensor_options.h"

namespace lidar_slam {

struct Config {
  /// Back-end preset, lidar_slam | lego_loam (backend_preset.h): fills the odometry and
  /// mapping keys the config does not set itself.
  std::string backend = "lidar_slam";
  /// The preset keys ("mapping.ground_weight", ...) the config's text set itself; not a key.
  std::set<std::string> backend_given;
  SensorOptions sensor;
  GroundOptions ground;
  SegmentationOptions segmentation;
  FeatureOptions features;
  OdometryOptions odometry;
  MappingOptions mapping;
  MovingOptions moving;
  EvalOptions eval;
};

template <class V>
void visit(V& v, Config& c) {
  v.choice("backend", c.backend,
           "lidar_slam | lego_loam (back-end preset; the keys it filled are commented out)",
           {"lidar_slam", "lego_loam"});
  v.section("sensor", c.sensor, "the LiDAR and its mount");
  v.section("ground", c.ground, "ground extraction");
  v.section("segmentation", c.segmentation, "point segmentation");
  v.section("features", c.features, "LOAM features");
  v.section("odometry", c.odometry, "two-step scan-to-scan odometry");
  v.section("mapping", c.mapping, "scan-to-map refinement");
  v.section("moving", c.moving, "points moving with the vehicle");
  v.section("eval", c.eval, "evaluation against a reference");
}

/// Loads a YAML file over the defaults. Unknown keys, wrong types and out-of-range values are
/// input errors naming the key, the file and the line. Cross-field checks run last.
Config load_config(const std::string& path);
/// Same, from text; `name` is used in error messages.
Config parse_config(const std::string& yaml_text, const std::string& name);
/// The resolved config as YAML with a comment per key; parse_config(dump_config(c)) == c.
std::string dump_config(const Config& config);
/// Cross-field checks (table length = rows, method name known, ...); throws an input error.
void validate_config(const Config& config, const std::string& name);

}  // namespace lidar_slam
