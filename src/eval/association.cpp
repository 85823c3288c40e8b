#include "lidar_slam/eval/association.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace lidar_slam {
namespace {

// Stamps parsed from the same text differ by rounding only; closer than this is "the same".
constexpr double kSameStampS = 1e-6;

// Seconds since 1970 of 2000-01-01: anything later is taken for an epoch time in hints.
constexpr double kEpochHintS = 946684800.0;

}  // namespace

ReferenceSample interpolate(const ReferenceSample& a, const ReferenceSample& b, double stamp) {
  const double span = b.stamp - a.stamp;
  const double w = span > 0.0 ? std::clamp((stamp - a.stamp) / span, 0.0, 1.0) : 0.0;
  ReferenceSample out = w < 0.5 ? a : b;  // accuracy, fix, hdop: nearest sample
  out.stamp = stamp;
  out.position = (1.0 - w) * a.position + w * b.position;
  out.orientation = a.orientation.slerp(w, b.orientation);
  return out;
}

Association associate(const Trajectory& trajectory, const Reference& reference,
                      const AssociationOptions& options) {
  Association out;
  out.clock_offset_s = options.clock_offset_s;
  out.max_gap_s = options.max_gap_s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.trajectory_first =
      trajectory.empty() ? nan : trajectory.front().stamp + options.clock_offset_s;
  out.trajectory_last = trajectory.empty() ? nan : trajectory.back().stamp + options.clock_offset_s;
  const auto& samples = reference.samples;
  out.reference_first = samples.empty() ? nan : samples.front().stamp;
  out.reference_last = samples.empty() ? nan : samples.back().stamp;

  auto reject = [&](const char* reason) {
    ++out.unmatched;
    ++out.reasons[reason];
  };
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const double t = trajectory[i].stamp + options.clock_offset_s;
    if (samples.empty() || t < samples.front().stamp - kSameStampS) {
      reject("before the reference starts");
      continue;
    }
    if (t > samples.back().stamp + kSameStampS) {
      reject("after the reference ends");
      continue;
    }
    // First sample later than t; its predecessor is at or before t.
    auto upper =
        std::upper_bound(samples.begin(), samples.end(), t,
                         [](double value, const ReferenceSample& s) { return value < s.stamp; });
    const std::size_t hi = std::min<std::size_t>(static_cast<std::size_t>(upper - samples.begin()),
                                                 samples.size() - 1);
    const std::size_t lo = hi > 0 ? hi - 1 : 0;
    MatchedFrame m;
    m.frame = i;
    m.stamp = t;
    m.estimate = trajectory[i].pose;
    if (std::abs(samples[lo].stamp - t) <= kSameStampS) {
      m.reference = samples[lo];
    } else if (std::abs(samples[hi].stamp - t) <= kSameStampS) {
      m.reference = samples[hi];
    } else if (samples[hi].stamp - samples[lo].stamp > options.max_gap_s) {
      reject("reference gap wider than max_gap_s");
      continue;
    } else {
      m.reference = interpolate(samples[lo], samples[hi], t);
    }
    m.reference.stamp = t;
    out.matched.push_back(m);
  }
  return out;
}

std::string explain_time_ranges(const Association& a) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << "trajectory times (after the clock offset " << a.clock_offset_s
      << " s) span " << a.trajectory_first << " .. " << a.trajectory_last
      << " s; reference times span " << a.reference_first << " .. " << a.reference_last << " s";
  const bool traj_epoch = a.trajectory_first > kEpochHintS;
  const bool ref_epoch = a.reference_first > kEpochHintS;
  if (traj_epoch != ref_epoch) {
    out << ". One clock is seconds since the Unix epoch and the other is not: give the frame "
           "times of the recording (--times) or a --clock-offset";
  } else if (a.trajectory_last < a.reference_first || a.trajectory_first > a.reference_last) {
    out << ". The ranges do not overlap: check --clock-offset (difference of the starts: "
        << a.reference_first - a.trajectory_first << " s)";
  } else {
    out << ". The ranges overlap, so reference gaps (max_gap_s " << a.max_gap_s
        << " s) must have rejected the frames";
  }
  return out.str();
}

}  // namespace lidar_slam
