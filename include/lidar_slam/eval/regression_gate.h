#pragma once
// The CI gate on drift %: a fixed ceiling (--max-drift-pct) and/or a baseline file with the
// expected drift % per sequence and method and a tolerance. A failed check is a regression
// (exit code 3 in the CLI), reported with the method and the margin.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lidar_slam {

struct BaselineEntry {
  double drift_pct = 0.0;
  double tolerance_pct = 0.0;
  std::size_t line = 0;  ///< in the baseline file, for messages
};

/// baseline.yaml:
///   sequences:
///     demo:
///       lego: {drift_pct: 1.2}                      # tolerance: default_tolerance_pct
///       gpf: {drift_pct: 1.2, tolerance_pct: 0.5}   # an explicit tolerance
struct Baseline {
  std::string file;
  std::int64_t sequences_line = 1;  ///< the 'sequences:' key's line: a sequence not found there
  std::map<std::string, std::map<std::string, BaselineEntry>> sequences;
};

/// The run is deterministic, so a baseline's tolerance is headroom for legitimate numeric
/// changes only (compiler, platform, float order): a tenth of the figure, so that slow drift
/// upwards fails within a few steps, and at least a floor where a tenth is less than a change
/// of float order alone moved a figure (demo lego 0.056 -> 0.068 %, 0.012 points, when the
/// voxel order changed on 2026-12-14; a tenth of 0.056 is 0.006).
constexpr double kRelativeTolerance = 0.10;  ///< of the baseline figure
constexpr double kToleranceFloorPct = 0.02;  ///< percentage points (4.5 mm on the 22 m demo)
/// max(kRelativeTolerance * drift_pct, kToleranceFloorPct): used where an entry names none.
double default_tolerance_pct(double drift_pct);

/// Throws an input Error with file:line on a malformed file.
Baseline load_baseline(const std::string& path);
Baseline parse_baseline(const std::string& yaml_text, const std::string& name);

struct GateCheck {
  std::string method;
  double drift_pct = 0.0;
  double limit_pct = 0.0;
  std::string limit_source;  ///< "--max-drift-pct" or "baseline FILE:LINE (x % + y %)"
  bool passed = true;
  double margin_pct = 0.0;  ///< limit - drift: negative by how much it regressed
  std::string message;
};

struct GateResult {
  bool enabled = false;  ///< false when neither a ceiling nor a baseline was given
  std::vector<GateCheck> checks;
  std::vector<std::string> notes;  ///< methods without a baseline entry, ...
  bool passed() const;
};

struct MethodDrift {
  std::string method;
  double drift_pct = 0.0;
};

/// `sequence` selects the baseline section; it may be empty when the file holds exactly one
/// sequence. Throws an input Error when the sequence is not in the baseline.
GateResult check_drift(const std::vector<MethodDrift>& drifts, std::optional<double> max_drift_pct,
                       const Baseline* baseline, const std::string& sequence);

}  // namespace lidar_slam
