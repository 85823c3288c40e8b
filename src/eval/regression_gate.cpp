#include "lidar_slam/eval/regression_gate.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/yaml_text.h"

namespace lidar_slam {
namespace {

std::int64_t line_of(const YAML::Node& node) { return node.Mark().line + 1; }

// A key as text. yaml-cpp throws its own exception for a map or sequence used as a key
// ("{a: b}: 1"), which would end the process as an internal error.
std::string key_text(const YAML::Node& key, const std::string& file) {
  if (!key.IsScalar()) throw_input_error(file, line_of(key), "a key must be a plain name");
  return key.Scalar();
}

double number(const YAML::Node& node, const std::string& key, const std::string& file) {
  const YAML::Node value = node[key];
  if (!value) throw_input_error(file, line_of(node), "missing '" + key + "'");
  double number = 0.0;
  try {
    number = value.as<double>();
  } catch (const YAML::BadConversion&) {
    throw_input_error(file, line_of(value), "'" + key + "' must be a number");
  }
  // YAML reads .nan and .inf as numbers; a gate limit must be a figure.
  if (!std::isfinite(number))
    throw_input_error(file, line_of(value), "'" + key + "' is not finite");
  return number;
}

std::string pct(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3f %%", value);
  return buffer;
}

}  // namespace

double default_tolerance_pct(double drift_pct) {
  return std::max(kRelativeTolerance * drift_pct, kToleranceFloorPct);
}

Baseline parse_baseline(const std::string& yaml_text, const std::string& name) {
  const YAML::Node root = yaml::parse_document(yaml_text, name);
  if (!root.IsMap() || !root["sequences"] || !root["sequences"].IsMap()) {
    throw_input_error(name, 1, "a baseline must have a 'sequences' map");
  }
  Baseline baseline;
  baseline.file = name;
  for (const auto& kv : root) {
    if (kv.first.IsScalar() && kv.first.Scalar() == "sequences") {
      baseline.sequences_line = line_of(kv.first);
    }
  }
  for (const auto& seq : root["sequences"]) {
    const std::string sequence = key_text(seq.first, name);
    if (!seq.second.IsMap())
      throw_input_error(name, line_of(seq.second),
                        "'" + sequence + "' must map methods to entries");
    for (const auto& method : seq.second) {
      const YAML::Node& node = method.second;
      const std::string method_name = key_text(method.first, name);
      if (!node.IsMap()) {
        throw_input_error(
            name, line_of(node),
            "'" + sequence + "." + method_name + "' must be {drift_pct: X, tolerance_pct: Y}");
      }
      for (const auto& kv : node) {
        const std::string key = key_text(kv.first, name);
        if (key != "drift_pct" && key != "tolerance_pct" && key != "measured") {
          throw_input_error(name, line_of(kv.first), "unknown key '" + key + "'");
        }
      }
      BaselineEntry entry;
      entry.drift_pct = number(node, "drift_pct", name);
      entry.tolerance_pct = node["tolerance_pct"] ? number(node, "tolerance_pct", name)
                                                  : default_tolerance_pct(entry.drift_pct);
      if (entry.drift_pct < 0.0 || entry.tolerance_pct < 0.0) {
        throw_input_error(name, line_of(node), "drift_pct and tolerance_pct must be >= 0");
      }
      entry.line = static_cast<std::size_t>(line_of(method.first));
      baseline.sequences[sequence][method_name] = entry;
    }
  }
  return baseline;
}

Baseline load_baseline(const std::string& path) {
  return parse_baseline(yaml::read_file_text(path, "baseline file"), path);
}

bool GateResult::passed() const {
  for (const GateCheck& c : checks) {
    if (!c.passed) return false;
  }
  return true;
}

GateResult check_drift(const std::vector<MethodDrift>& drifts, std::optional<double> max_drift_pct,
                       const Baseline* baseline, const std::string& sequence) {
  GateResult gate;
  gate.enabled = max_drift_pct.has_value() || baseline != nullptr;
  const std::map<std::string, BaselineEntry>* entries = nullptr;
  if (baseline) {
    std::string key = sequence;
    if (key.empty() && baseline->sequences.size() == 1) key = baseline->sequences.begin()->first;
    auto it = baseline->sequences.find(key);
    if (it == baseline->sequences.end()) {
      std::string known;
      for (const auto& kv : baseline->sequences) known += (known.empty() ? "" : ", ") + kv.first;
      throw_input_error(baseline->file, baseline->sequences_line,
                        "no sequence '" + key + "' in the baseline (it has: " + known +
                            "); name it with --sequence");
    }
    entries = &it->second;
  }
  auto add = [&](const MethodDrift& d, double limit, const std::string& source) {
    GateCheck c;
    c.method = d.method;
    c.drift_pct = d.drift_pct;
    c.limit_pct = limit;
    c.limit_source = source;
    c.margin_pct = limit - d.drift_pct;
    c.passed = d.drift_pct <= limit;
    c.message = d.method + ": drift " + pct(d.drift_pct) + (c.passed ? " within " : " exceeds ") +
                pct(limit) + " (" + source + ") " +
                (c.passed ? "with a margin of " + pct(c.margin_pct) : "by " + pct(-c.margin_pct));
    gate.checks.push_back(c);
  };
  for (const MethodDrift& d : drifts) {
    if (max_drift_pct) add(d, *max_drift_pct, "--max-drift-pct");
    if (!entries) continue;
    auto it = entries->find(d.method);
    if (it == entries->end()) {
      gate.notes.push_back(d.method + ": no baseline entry, not gated by the baseline");
      continue;
    }
    const BaselineEntry& e = it->second;
    add(d, e.drift_pct + e.tolerance_pct,
        "baseline " + baseline->file + ":" + std::to_string(e.line) + ", " + pct(e.drift_pct) +
            " + tolerance " + pct(e.tolerance_pct));
  }
  return gate;
}

}  // namespace lidar_slam
