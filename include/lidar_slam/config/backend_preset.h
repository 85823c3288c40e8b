#pragma once
// Back-end presets. `backend: lidar_slam` (the default) is ours: the defaults in
// backend_options.h. `backend: lego_loam` is LeGO-LOAM's published behaviour (shared
// reference sections 5-6) wherever our back end has an equivalent (docs/ALGORITHMS.md lists
// each key under each preset, and what has no equivalent). A preset fills every key of
// backend_preset_keys() that the config does not set itself, so a key given explicitly wins.
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "lidar_slam/config/config.h"

namespace lidar_slam {

/// One option's value, keyed by "section.key" in an OptionValues map.
using OptionValue = std::variant<bool, int, double, std::string>;
using OptionValues = std::map<std::string, OptionValue>;

/// The preset names, the default first.
const std::vector<std::string>& backend_preset_names();
/// The keys a preset sets, "odometry.max_iterations", "mapping.ground_weight", ...
const std::set<std::string>& backend_preset_keys();
/// Preset `name`'s value of every preset key; an input error for an unknown name.
OptionValues backend_preset_values(const std::string& name);
/// The config's value of every preset key.
OptionValues backend_values(const Config& config);
/// Whether the config sets `key` itself: it was in the config's text, or it holds a value
/// other than its preset's (set by code). Otherwise its preset filled it.
bool backend_key_given(const Config& config, const std::string& key);
/// The same config under back end `name`: every preset key it does not set itself takes
/// that preset's value. with_backend(c, c.backend) == c.
Config with_backend(const Config& config, const std::string& name);

}  // namespace lidar_slam
