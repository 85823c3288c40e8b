#include "lidar_slam/frontend/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <ostream>

#include "lidar_slam/common/error.h"
#include "lidar_slam/frontend/elevation_table.h"

namespace lidar_slam {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
/// Elevation gap (degrees) that separates two beams when there is no ring field: beams of the
/// sensors in reach are 0.33 deg or more apart, while the returns of one beam spread by a few
/// hundredths (range noise moves a return along its ray, not across).
constexpr double kClusterGapDeg = 0.1;
/// A cluster with fewer returns than this share of the median cluster is stray returns
/// (mixed pixels between beams), not a beam.
constexpr double kStrayClusterShare = 0.02;
/// Explicit columns this many times the firings found leave at least a fifth of the range
/// image's columns empty: stripes that break the row-by-row neighbourhood searches.
constexpr double kStripedRatio = 1.25;
/// Share of the returns beyond the elevation table above which the table is reported.
constexpr double kOutsideShare = 0.01;

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

struct Return {
  double elevation_deg;
  double azimuth_deg;
  int ring;
};

/// Rows from the storage order of a laser-by-laser cloud (KITTI), whatever its beam count:
/// rows_from_scan_order takes up to twice the lasers it is told of, so trying halving counts
/// finds it; empty when the cloud is not stored that way.
std::vector<std::int16_t> scan_order_beams(const Scan& scan) {
  std::vector<float> azimuth;
  azimuth.reserve(scan.points.size());
  for (const Point& p : scan.points) azimuth.push_back(std::atan2(p.y, p.x));
  for (int rows = 512; rows >= 4; rows /= 2) {
    std::vector<std::int16_t> beams = rows_from_scan_order(scan.points, azimuth, rows);
    if (beams.empty()) continue;
    std::vector<bool> seen(static_cast<std::size_t>(rows), false);
    for (std::int16_t b : beams) {
      if (b >= 0) seen[static_cast<std::size_t>(b)] = true;
    }
    const auto lasers = static_cast<int>(std::count(seen.begin(), seen.end(), true));
    // Numbered from the top when stored top-down: again with the count itself, so the rows
    // are 0 .. lasers - 1 with row 0 the lowest laser.
    return lasers == rows ? beams : rows_from_scan_order(scan.points, azimuth, lasers);
  }
  return {};
}

/// The returns of one scan within the range limits, with their beam when the ring field or
/// the storage order gives it (-1 otherwise).
std::vector<Return> returns_of(const Scan& scan, double min_range, double max_range,
                               const std::vector<std::int16_t>& ordered_beams) {
  std::vector<Return> out;
  out.reserve(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Point& p = scan.points[i];
    const double horizontal = std::hypot(static_cast<double>(p.x), static_cast<double>(p.y));
    const double range = std::hypot(horizontal, static_cast<double>(p.z));
    if (!(range >= min_range && range <= max_range) || horizontal <= 0.0) continue;
    const int beam = scan.has_ring ? p.ring : ordered_beams.empty() ? -1 : ordered_beams[i];
    out.push_back({std::atan2(static_cast<double>(p.z), horizontal) * kRadToDeg,
                   std::atan2(static_cast<double>(p.y), static_cast<double>(p.x)) * kRadToDeg,
                   beam});
  }
  return out;
}

/// Per-beam medians of the ring field; rings without a return are filled in linearly from
/// their neighbours so the table keeps one entry per ring.
std::vector<double> ring_elevations(const std::vector<std::vector<Return>>& scans, int rows) {
  std::vector<std::vector<double>> per_ring(static_cast<std::size_t>(rows));
  for (const auto& scan : scans) {
    for (const Return& r : scan) {
      if (r.ring >= 0) per_ring[static_cast<std::size_t>(r.ring)].push_back(r.elevation_deg);
    }
  }
  std::vector<double> table;
  std::vector<int> known;
  for (int k = 0; k < rows; ++k) {
    table.push_back(median(per_ring[static_cast<std::size_t>(k)]));
    if (!std::isnan(table.back())) known.push_back(k);
  }
  if (known.size() < 2) return {};
  for (int k = 0; k < rows; ++k) {
    if (!std::isnan(table[static_cast<std::size_t>(k)])) continue;
    // Between (or beyond) the two nearest known rings.
    auto above = std::upper_bound(known.begin(), known.end(), k);
    if (above == known.end()) --above;
    if (above == known.begin()) ++above;
    const int hi = *above;
    const int lo = *(above - 1);
    const double step =
        (table[static_cast<std::size_t>(hi)] - table[static_cast<std::size_t>(lo)]) / (hi - lo);
    table[static_cast<std::size_t>(k)] = table[static_cast<std::size_t>(lo)] + (k - lo) * step;
  }
  return table;
}

/// Beams as clusters of sorted elevations, stray clusters dropped; medians, lowest first.
std::vector<double> elevation_clusters(const std::vector<std::vector<Return>>& scans) {
  std::vector<double> all;
  for (const auto& scan : scans) {
    for (const Return& r : scan) all.push_back(r.elevation_deg);
  }
  if (all.empty()) return {};
  std::sort(all.begin(), all.end());
  std::vector<std::pair<std::size_t, std::size_t>> clusters;  // [begin, end)
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= all.size(); ++i) {
    if (i == all.size() || all[i] - all[i - 1] > kClusterGapDeg) {
      clusters.emplace_back(begin, i);
      begin = i;
    }
  }
  std::vector<double> sizes;
  for (const auto& [b, e] : clusters) sizes.push_back(static_cast<double>(e - b));
  const double floor_size = kStrayClusterShare * median(sizes);
  std::vector<double> table;
  for (const auto& [b, e] : clusters) {
    if (static_cast<double>(e - b) >= floor_size) table.push_back(all[b + (e - b) / 2]);
  }
  return table;
}

/// Median gap between azimuth-neighbours of one beam, over every beam of every scan (the
/// wrap from the last return back to the first counts too).
std::pair<double, std::size_t> azimuth_step(const std::vector<std::vector<Return>>& scans,
                                            const std::vector<double>& table, bool ring) {
  std::vector<double> steps;
  for (const auto& scan : scans) {
    std::vector<std::vector<double>> per_beam(table.size());
    for (const Return& r : scan) {
      const int beam = ring ? r.ring : nearest_row(table, r.elevation_deg);
      if (beam >= 0 && beam < static_cast<int>(table.size())) {
        per_beam[static_cast<std::size_t>(beam)].push_back(r.azimuth_deg);
      }
    }
    for (std::vector<double>& azimuths : per_beam) {
      if (azimuths.size() < 2) continue;
      std::sort(azimuths.begin(), azimuths.end());
      // Repeated azimuths (dual returns) are one firing.
      for (std::size_t i = 1; i < azimuths.size(); ++i) {
        const double step = azimuths[i] - azimuths[i - 1];
        if (step > 1e-4) steps.push_back(step);
      }
      const double wrap = azimuths.front() + 360.0 - azimuths.back();
      if (wrap > 1e-4) steps.push_back(wrap);
    }
  }
  return {median(steps), steps.size()};
}

struct Sample {
  std::vector<std::vector<Return>> returns;  ///< per scan
  bool ring = false;                         ///< every return has its beam (ring or order)
  std::string beams_from;                    ///< "ring", "scan order" or "elevation clusters"
  int max_ring = -1;
};

Sample sample_of(const std::vector<Scan>& scans, double min_range, double max_range) {
  Sample sample;
  bool ring = !scans.empty();
  bool ordered = !scans.empty();
  for (const Scan& scan : scans) {
    const std::vector<std::int16_t> beams =
        scan.has_ring ? std::vector<std::int16_t>{} : scan_order_beams(scan);
    sample.returns.push_back(returns_of(scan, min_range, max_range, beams));
    ring = ring && scan.has_ring;
    ordered = ordered && (scan.has_ring || !beams.empty());
    for (const Return& r : sample.returns.back())
      sample.max_ring = std::max(sample.max_ring, r.ring);
  }
  sample.ring = ring || ordered;
  sample.beams_from = ring ? "ring" : ordered ? "scan order" : "elevation clusters";
  return sample;
}

SensorEstimate estimate_from(const Sample& sample) {
  SensorEstimate found;
  found.scans = sample.returns.size();
  for (const auto& scan : sample.returns) found.returns += scan.size();
  if (found.returns == 0) return found;
  found.rows_from = sample.beams_from;
  found.elevations_deg = sample.ring ? ring_elevations(sample.returns, sample.max_ring + 1)
                                     : elevation_clusters(sample.returns);
  if (found.elevations_deg.empty()) return found;
  found.rows = static_cast<int>(found.elevations_deg.size());
  const auto [step, count] = azimuth_step(sample.returns, found.elevations_deg, sample.ring);
  found.azimuth_step_deg = step;
  found.azimuth_steps = count;
  if (count > 0 && step > 0.0) found.columns = static_cast<int>(std::lround(360.0 / step));
  return found;
}

bool increasing(const std::vector<double>& table) {
  for (std::size_t k = 1; k < table.size(); ++k) {
    if (!(table[k] > table[k - 1])) return false;
  }
  return true;
}

/// `rows` elevations evenly from the lowest to the highest beam found.
std::vector<double> spread(const std::vector<double>& found, int rows) {
  const double low = *std::min_element(found.begin(), found.end());
  const double high = *std::max_element(found.begin(), found.end());
  std::vector<double> table;
  for (int k = 0; k < rows; ++k) table.push_back(low + (high - low) * k / std::max(1, rows - 1));
  return table;
}

[[noreturn]] void cannot_find(const std::string& what, const std::string& key) {
  throw_input_error(what, -1,
                    "sensor." + key +
                        " is auto but the first scans hold no return within "
                        "[min_range, max_range] to find it from: give sensor." +
                        key);
}

void resolve_elevations(const SensorOptions& c, const std::string& what, ResolvedSensor& out) {
  SensorOptions& s = out.sensor;
  const SensorEstimate& found = out.found;
  if (!c.elevation_table_deg.empty()) {
    out.elevation_source = "config table";
    if (c.rows == SensorOptions::kAuto) s.rows = static_cast<int>(c.elevation_table_deg.size());
    return;
  }
  if (c.rows == SensorOptions::kAuto) {
    if (found.rows == 0) cannot_find(what, "rows");
    s.rows = found.rows;
  }
  if (!std::isnan(c.elevation_bottom_deg)) {
    out.elevation_source = "config linear";
    return;
  }
  if (found.rows == 0) cannot_find(what, "elevation_table_deg");
  out.elevation_source = "data";
  s.elevation_table_deg = found.elevations_deg;
  if (s.rows != found.rows || !increasing(found.elevations_deg)) {
    if (!increasing(found.elevations_deg)) {
      out.warnings.push_back(
          "the ring field's beams are not in increasing elevation: rows get "
          "evenly spread elevations; give sensor.elevation_table_deg");
    }
    s.elevation_table_deg = spread(found.elevations_deg, s.rows);
  }
}

void resolve_columns(const SensorOptions& c, const std::string& what, ResolvedSensor& out) {
  out.columns_source = c.columns == SensorOptions::kAuto ? "data" : "config";
  if (c.columns != SensorOptions::kAuto) return;
  if (out.found.columns == 0) cannot_find(what, "columns");
  out.sensor.columns = std::clamp(out.found.columns, 16, 16384);
}

void check_columns(const SensorOptions& c, const SensorEstimate& found,
                   std::vector<std::string>& warnings) {
  if (c.columns == SensorOptions::kAuto || found.columns == 0) return;
  const double ratio = static_cast<double>(c.columns) / found.columns;
  const std::string data = "the data has " + std::to_string(found.columns) +
                           " firings a turn (median azimuth step " +
                           fmt("%.4f", found.azimuth_step_deg) + " deg)";
  const std::string use = ": use columns: " + std::to_string(found.columns) + " (or auto)";
  if (ratio > kStripedRatio) {
    warnings.push_back("sensor.columns = " + std::to_string(c.columns) + " but " + data + ", so " +
                       fmt("%.0f", 100.0 * (1.0 - 1.0 / ratio)) +
                       " % of the range image's columns stay empty (stripes)" + use);
  } else if (ratio < 0.5) {
    warnings.push_back("sensor.columns = " + std::to_string(c.columns) + " but " + data +
                       ", so two or more returns share each cell and all but one are lost" + use);
  }
}

/// How projection will place the rows: "ring", "scan-order" or "elevation" (range_image.h).
std::string row_placement(const std::vector<Scan>& scans, int rows) {
  if (scans.empty()) return "elevation";
  if (scans.front().has_ring) return "ring";
  const std::vector<Point>& points = scans.front().points;
  std::vector<float> azimuth;
  azimuth.reserve(points.size());
  for (const Point& p : points) azimuth.push_back(std::atan2(p.y, p.x));
  return rows_from_scan_order(points, azimuth, rows).empty() ? "elevation" : "scan-order";
}

std::string beams_found(const SensorEstimate& found) {
  const auto [low, high] =
      std::minmax_element(found.elevations_deg.begin(), found.elevations_deg.end());
  return "the data has " + std::to_string(found.rows) + " beams (" + found.rows_from + ") at " +
         fmt("%.2f .. %.2f deg", *low, *high);
}

/// Explicit rows or elevations that leave returns unplaced or rows empty. Rows from the scan
/// order (KITTI) are the file's lasers and need no table, so they are not checked.
void check_rows(const SensorOptions& c, const std::vector<Scan>& scans, const Sample& sample,
                ResolvedSensor& out) {
  const bool given = c.rows != SensorOptions::kAuto || !c.elevation_table_deg.empty() ||
                     !std::isnan(c.elevation_bottom_deg);
  const SensorOptions& s = out.sensor;
  if (!given || out.found.rows == 0) return;
  const std::string placement = row_placement(scans, s.rows);
  if (placement == "scan-order") return;
  const bool ring = placement == "ring";
  const std::vector<double> table = elevation_table(s);
  std::vector<std::size_t> per_row(static_cast<std::size_t>(s.rows), 0);
  std::size_t outside = 0;
  std::size_t total = 0;
  for (const auto& scan : sample.returns) {
    for (const Return& r : scan) {
      const int row = ring ? r.ring : nearest_row(table, r.elevation_deg);
      ++total;
      if (row < 0 || row >= s.rows) {
        ++outside;
      } else {
        ++per_row[static_cast<std::size_t>(row)];
      }
    }
  }
  const std::string use = beams_found(out.found) + ": use rows: " + std::to_string(out.found.rows) +
                          (ring ? " (or auto)" : " and no elevation keys (auto)");
  if (static_cast<double>(outside) > kOutsideShare * static_cast<double>(total)) {
    const std::string share = fmt("%.1f", 100.0 * static_cast<double>(outside) / total);
    out.warnings.push_back(
        share +
        (ring ? " % of the returns have a ring beyond sensor.rows = " + std::to_string(s.rows) +
                    " and are dropped; "
              : " % of the returns lie outside the elevation table (" +
                    fmt("%.2f .. %.2f deg", table.front(), table.back()) + ") and are dropped; ") +
        use);
  }
  const auto empty = static_cast<std::size_t>(std::count(per_row.begin(), per_row.end(), 0U));
  if (empty > 0) {
    out.warnings.push_back(std::to_string(empty) + " of the " + std::to_string(s.rows) +
                           " rows get no return in the first " +
                           std::to_string(sample.returns.size()) + " scans; " + use);
  }
}

}  // namespace

SensorEstimate estimate_sensor(const std::vector<Scan>& scans, double min_range, double max_range) {
  return estimate_from(sample_of(scans, min_range, max_range));
}

ResolvedSensor resolve_sensor(const SensorOptions& configured, const std::vector<Scan>& scans,
                              const std::string& what) {
  ResolvedSensor out;
  out.sensor = configured;
  const Sample sample = sample_of(scans, configured.min_range, configured.max_range);
  out.found = estimate_from(sample);
  out.rows_source = configured.rows != SensorOptions::kAuto   ? "config"
                    : !configured.elevation_table_deg.empty() ? "config table"
                                                              : "data, " + out.found.rows_from;
  resolve_elevations(configured, what, out);
  resolve_columns(configured, what, out);
  check_columns(configured, out.found, out.warnings);
  check_rows(configured, scans, sample, out);
  return out;
}

std::string describe(const ResolvedSensor& r) {
  const std::vector<double> table = elevation_table(r.sensor);
  std::string text = "sensor: " + std::to_string(r.sensor.rows) + " rows (" + r.rows_source +
                     "), " + std::to_string(r.sensor.columns) + " columns (" + r.columns_source;
  if (r.found.columns > 0) {
    text += "; the data: " + std::to_string(r.found.columns) + " a turn, median azimuth step " +
            fmt("%.4f deg over %.0f steps in %.0f scans", r.found.azimuth_step_deg,
                static_cast<double>(r.found.azimuth_steps), static_cast<double>(r.found.scans));
  }
  text += "), elevations " + fmt("%.2f .. %.2f deg", table.front(), table.back()) + " (" +
          r.elevation_source + ")";
  return text;
}

ResolvedSensor resolve_sensor(const SensorOptions& configured, const FrameSource& source,
                              std::size_t first, std::size_t end) {
  std::vector<Scan> scans;
  for (std::size_t i = first; i < end && scans.size() < kSensorSampleScans; ++i) {
    scans.push_back(source.read(i));
  }
  const std::string what = scans.empty() ? std::string("sequence") : scans.front().path;
  return resolve_sensor(configured, scans, what);
}

void report_sensor(const ResolvedSensor& resolved, std::ostream& out) {
  out << describe(resolved) << "\n";
  for (const std::string& w : resolved.warnings) out << "warning: " << w << "\n";
}

}  // namespace lidar_slam
