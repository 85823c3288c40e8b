#pragma once
#include <string>

#include "lidar_slam/config/field.h"

namespace lidar_slam {

struct EvalOptions {
  /// auto | origin | start-attitude | first-metres | se3 | sim3. auto = origin when the
  /// reference has orientation (OXTS, poses), start-attitude for position-only logs.
  std::string align = "auto";
  /// Shortest window of first-metres and start-attitude alignment, m of reference path.
  double first_metres = 10.0;
  /// Longest start-attitude window, m: it grows from first_metres until the rotation is known
  /// to 0.05 deg, up to this (and at most half the path).
  double start_window_max_m = 200.0;
  /// "roll,pitch[,yaw]" in degrees: the vehicle's attitude at the start, instead of the estimate
  /// from the path; "" estimates it. Position-only references only.
  std::string start_attitude;
  double max_gap_s = 0.5;         ///< reference neighbours farther apart reject the frame
  double clock_offset_s = 0.0;    ///< added to trajectory times before association
  std::string reference = "ins";  ///< OXTS only: ins (integrated velocities) | gps (positions)
  /// Minimum GPS fix accepted: none | single | dgps | float | fixed.
  std::string min_fix = "single";
  double rpe_delta_m = 10.0;  ///< RPE segment length
};

template <class V>
void visit(V& v, EvalOptions& o) {
  v.field("align", o.align, "auto | origin | first-metres | se3 | sim3");
  v.field("first_metres", o.first_metres, "shortest alignment window (m)", 0.0, 1e6);
  v.field("start_window_max_m", o.start_window_max_m, "longest start-attitude window (m)", 0.0,
          1e6);
  v.field("start_attitude", o.start_attitude, "roll,pitch[,yaw] deg at the start; empty: estimate");
  v.field("max_gap_s", o.max_gap_s, "max reference gap around a frame", 0.0, 1e6);
  v.field("clock_offset_s", o.clock_offset_s, "added to trajectory times", -1e9, 1e9);
  v.field("reference", o.reference, "OXTS: ins | gps");
  v.field("min_fix", o.min_fix, "none | single | dgps | float | fixed");
  v.field("rpe_delta_m", o.rpe_delta_m, "RPE segment length", 0.0, 1e6);
}

}  // namespace lidar_slam
