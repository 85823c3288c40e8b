#include "lidar_slam/eval/kitti_segments.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace lidar_slam {
namespace {

double rotation_angle(const Eigen::Matrix3d& r) {
  // Clamped like the KITTI devkit: rounding can push the trace just outside [-1, 3].
  const double c = std::clamp(0.5 * (r.trace() - 1.0), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace

KittiSegmentMetrics kitti_segment_error(const std::vector<AlignedFrame>& frames,
                                        bool with_orientation, const KittiSegmentOptions& options) {
  KittiSegmentMetrics m;
  m.has_rotation = with_orientation;
  m.lengths_m = options.lengths_m;
  if (frames.empty() || options.lengths_m.empty()) return m;
  const double distance = frames.back().distance_m;
  const double shortest = *std::min_element(options.lengths_m.begin(), options.lengths_m.end());
  if (distance <= shortest && distance > 0.0) {
    m.scaled = true;
    m.scale = distance / 1000.0;
    for (double& l : m.lengths_m) l *= m.scale;
    std::ostringstream note;
    note.precision(1);
    note << std::fixed << "path of " << distance << " m is not longer than " << shortest
         << " m: segment lengths scaled by " << std::setprecision(4) << m.scale << " to "
         << std::setprecision(1) << m.lengths_m.front() << " .. " << m.lengths_m.back() << " m";
    m.note = note.str();
  }
  double t_sum = 0.0, r_sum = 0.0;
  const std::size_t step = std::max<std::size_t>(1, options.step_frames);
  for (std::size_t first = 0; first < frames.size(); first += step) {
    for (double length : m.lengths_m) {
      const double target = frames[first].distance_m + length;
      auto it = std::find_if(frames.begin() + static_cast<std::ptrdiff_t>(first), frames.end(),
                             [&](const AlignedFrame& f) { return f.distance_m > target; });
      if (it == frames.end()) continue;
      const AlignedFrame& a = frames[first];
      const AlignedFrame& b = *it;
      double t_err = 0.0, r_err = 0.0;
      if (with_orientation) {
        const Eigen::Isometry3d de = a.estimate.inverse() * b.estimate;
        const Eigen::Isometry3d dr = a.reference.inverse() * b.reference;
        const Eigen::Isometry3d err = de.inverse() * dr;
        t_err = err.translation().norm();
        r_err = rotation_angle(err.rotation());
      } else {
        const Eigen::Vector3d de = b.estimate.translation() - a.estimate.translation();
        const Eigen::Vector3d dr = b.reference.translation() - a.reference.translation();
        t_err = (de - dr).norm();
      }
      // Divided by the segment's actual length rather than the nominal one (as the devkit
      // does): the segment ends at the first frame past the nominal length, and on short,
      // coarsely sampled paths that overshoot would bias the ratio.
      const double actual = b.distance_m - a.distance_m;
      t_sum += t_err / actual;
      r_sum += r_err / actual;
      ++m.segments;
    }
  }
  if (m.segments > 0) {
    const double n = static_cast<double>(m.segments);
    m.translation_pct = 100.0 * t_sum / n;
    m.rotation_deg_per_m = with_orientation ? (r_sum / n) * 180.0 / M_PI : 0.0;
  } else if (m.note.empty()) {
    m.note = "no segment fits in the path";
  }
  return m;
}

}  // namespace lidar_slam
