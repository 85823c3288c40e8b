#include "lidar_slam/eval/reference_export.h"

#include <cstdio>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/trajectory_io.h"

namespace lidar_slam {
namespace {

std::string frame_comment(const EvalResult& r) {
  if (r.reference_kind == "poses") return "# frame: the pose file's own\n";
  return "# frame: local ENU (x east, y north, z up, m) about the log's first accepted fix\n";
}

std::string body_comment(const EvalResult& r) {
  if (r.reference_has_orientation) return "# body: " + r.reference_body_note + "\n";
  return "# positions only: " + r.reference_body_note +
         "; the rotations are the identity and carry nothing (evo: --pose_relation trans_part)\n";
}

}  // namespace

Trajectory associated_reference(const Trajectory& trajectory, const EvalResult& result) {
  Trajectory out;
  out.reserve(result.frames.size());
  for (const AlignedFrame& f : result.frames) {
    if (f.frame >= trajectory.size()) {
      throw Error(ErrorKind::kInternal, "matched frame beyond the trajectory");
    }
    out.push_back({trajectory[f.frame].stamp, f.reference});
  }
  return out;
}

std::string reference_export_tum(const Trajectory& trajectory, const EvalResult& result) {
  char clock[160];
  std::snprintf(clock, sizeof clock,
                "# clock: the trajectory's frame times (reference time minus the clock offset "
                "%.6f s)\n",
                result.association.clock_offset_s);
  return "# lidar_slam reference as associated: " + result.reference_kind + " from " +
         result.reference_file + ", " + std::to_string(result.frames.size()) + " of " +
         std::to_string(result.trajectory_frames) + " frames matched\n" + frame_comment(result) +
         body_comment(result) + clock + tum_text(associated_reference(trajectory, result));
}

}  // namespace lidar_slam
