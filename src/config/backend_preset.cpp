#include "lidar_slam/config/backend_preset.h"

#include <algorithm>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

/// Reads every field of an options struct into `out` as "prefix.key".
class Collect {
 public:
  Collect(OptionValues& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}
  template <class T>
  void field(const char* key, const T& value, const char*, double = 0, double = 0) {
    out_[prefix_ + key] = value;
  }
  void choice(const char* key, const std::string& value, const char*,
              const std::vector<std::string>&) {
    out_[prefix_ + key] = value;
  }

 private:
  OptionValues& out_;
  std::string prefix_;
};

/// Writes the fields named in `values` ("prefix.key") into an options struct.
class Assign {
 public:
  Assign(const OptionValues& values, std::string prefix)
      : values_(values), prefix_(std::move(prefix)) {}
  template <class T>
  void field(const char* key, T& value, const char*, double = 0, double = 0) {
    const auto it = values_.find(prefix_ + key);
    if (it != values_.end()) value = std::get<T>(it->second);
  }
  void choice(const char* key, std::string& value, const char*, const std::vector<std::string>&) {
    field(key, value, "");
  }

 private:
  const OptionValues& values_;
  std::string prefix_;
};

OptionValues collect(OdometryOptions odometry, MappingOptions mapping) {
  OptionValues all;
  Collect o(all, "odometry.");
  visit(o, odometry);
  Collect m(all, "mapping.");
  visit(m, mapping);
  OptionValues out;
  for (const std::string& key : backend_preset_keys()) out[key] = all.at(key);
  return out;
}

void assign(Config& config, const OptionValues& values) {
  Assign o(values, "odometry.");
  visit(o, config.odometry);
  Assign m(values, "mapping.");
  visit(m, config.mapping);
}

/// LeGO-LOAM's scan-to-scan odometry (reference section 5). Its residual weight
/// (1 - 1.8|d|, cut below 0.1, from the fifth iteration) is not a loss our solver has: the
/// Cauchy loss at 0.15 m gives the nearest IRLS weight (docs/ALGORITHMS.md).
OdometryOptions lego_odometry() {
  OdometryOptions o;
  o.max_iterations = 25;
  o.reassociate_every = 5;
  o.min_residuals = 10;
  o.nearest_sq_dist = 25.0;
  o.degeneracy_eigenvalue = 10.0;
  o.robust_loss = "cauchy";
  o.robust_loss_scale = 0.15;
  return o;
}

/// LeGO-LOAM's scan-to-map mapping (reference section 6): ground is a surface like any
/// other, matched over LOAM's five neighbours within 1 m^2, ungated and unweighted.
MappingOptions lego_mapping() {
  MappingOptions m;
  m.keyframe_distance = 0.3;
  m.keyframe_radius = 50.0;
  m.max_keyframes = 100000;  // every keyframe within the radius (loop closure off)
  m.corner_leaf = 0.2;
  m.surf_leaf = 0.4;
  m.scan_corner_leaf = 0.2;
  m.scan_surf_leaf = 0.4;
  m.ground_neighbours = 5;
  m.ground_max_sq_dist = 1.0;
  m.plane_min_spread = 0.0;
  m.max_line_distance = 0.0;
  m.ground_weight = 1.0;
  m.robust_loss = "cauchy";  // nearest to its weight 1 - 0.9|d|, cut below 0.1
  m.robust_loss_scale = 0.3;
  m.max_iterations = 10;
  m.reassociate_every = 1;
  m.min_residuals = 50;
  m.degeneracy_eigenvalue = 100.0;
  return m;
}

}  // namespace

const std::vector<std::string>& backend_preset_names() {
  static const std::vector<std::string> names{"lidar_slam", "lego_loam"};
  return names;
}

const std::set<std::string>& backend_preset_keys() {
  // Not here, because they do not change what LeGO-LOAM's behaviour is: the solvers and
  // search reuse (the same steps and matches either way), de-skew (a property of the data:
  // KITTI is de-skewed already), mapping on/off and its cadence (see docs/ALGORITHMS.md).
  static const std::set<std::string> keys{"odometry.max_iterations",
                                          "odometry.reassociate_every",
                                          "odometry.min_residuals",
                                          "odometry.nearest_sq_dist",
                                          "odometry.degeneracy_eigenvalue",
                                          "odometry.robust_loss",
                                          "odometry.robust_loss_scale",
                                          "mapping.keyframe_distance",
                                          "mapping.keyframe_radius",
                                          "mapping.max_keyframes",
                                          "mapping.corner_leaf",
                                          "mapping.surf_leaf",
                                          "mapping.scan_corner_leaf",
                                          "mapping.scan_surf_leaf",
                                          "mapping.ground_neighbours",
                                          "mapping.ground_max_sq_dist",
                                          "mapping.plane_min_spread",
                                          "mapping.max_line_distance",
                                          "mapping.ground_weight",
                                          "mapping.robust_loss",
                                          "mapping.robust_loss_scale",
                                          "mapping.max_iterations",
                                          "mapping.reassociate_every",
                                          "mapping.min_residuals",
                                          "mapping.degeneracy_eigenvalue"};
  return keys;
}

OptionValues backend_preset_values(const std::string& name) {
  if (name == "lidar_slam") return collect(OdometryOptions{}, MappingOptions{});
  if (name == "lego_loam") return collect(lego_odometry(), lego_mapping());
  throw Error(ErrorKind::kInput, "backend '" + name + "' is not one of lidar_slam, lego_loam");
}

OptionValues backend_values(const Config& config) {
  return collect(config.odometry, config.mapping);
}

bool backend_key_given(const Config& config, const std::string& key) {
  if (config.backend_given.count(key)) return true;
  return backend_values(config).at(key) != backend_preset_values(config.backend).at(key);
}

Config with_backend(const Config& config, const std::string& name) {
  const OptionValues own = backend_preset_values(config.backend);
  const OptionValues now = backend_values(config);
  OptionValues fill;
  for (const auto& [key, value] : backend_preset_values(name)) {
    if (!config.backend_given.count(key) && now.at(key) == own.at(key)) fill[key] = value;
  }
  Config out = config;
  assign(out, fill);
  out.backend = name;
  return out;
}

}  // namespace lidar_slam
