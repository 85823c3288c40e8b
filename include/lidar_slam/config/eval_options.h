#pragma once
#include <string>

#include "lidar_slam/config/field.h"

namespace lidar_slam {

struct EvalOptions {
  /// auto | origin | first-metres | se3 | sim3. auto = origin when the reference has
  /// orientation (OXTS, poses), first-metres for position-only logs (NMEA, CSV).
  std::string align = "auto";
  double first_metres = 10.0;      ///< path length used by first-metres alignment
  double max_gap_s = 0.5;          ///< reference neighbours farther apart reject the frame
  double clock_offset_s = 0.0;     ///< added to trajectory times before association
  std::string reference = "ins";   ///< OXTS only: ins (integrated velocities) | gps (positions)
  /// Minimum GPS fix accepted: none | single | dgps | float | fixed.
  std::string min_fix = "single";
  double rpe_delta_m = 10.0;       ///< RPE segment length
};

template <class V>
void visit(V& v, EvalOptions& o) {
  v.field("align", o.align, "auto | origin | first-metres | se3 | sim3");
  v.field("first_metres", o.first_metres, "path length for first-metres alignment", 0.0, 1e6);
  v.field("max_gap_s", o.max_gap_s, "max reference gap around a frame", 0.0, 1e6);
  v.field("clock_offset_s", o.clock_offset_s, "added to trajectory times", -1e9, 1e9);
  v.field("reference", o.reference, "OXTS: ins | gps");
  v.field("min_fix", o.min_fix, "none | single | dgps | float | fixed");
  v.field("rpe_delta_m", o.rpe_delta_m, "RPE segment length", 0.0, 1e6);
}

}  // namespace lidar_slam
