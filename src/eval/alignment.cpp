#include "lidar_slam/eval/alignment.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

Eigen::Matrix3Xd as_matrix(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = points[i];
  return m;
}

Eigen::Vector3d mean_of(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

/// RMS distance of the points from their best-fit line: 0 on a perfectly straight path.
double rms_off_line(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return 0.0;
  Eigen::Matrix3Xd centred = as_matrix(points).colwise() - mean_of(points);
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
  const Eigen::Vector3d s = svd.singularValues();
  return std::sqrt((s(1) * s(1) + s(2) * s(2)) / static_cast<double>(points.size()));
}

std::string metres(double m) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << m << " m";
  return out.str();
}

}  // namespace

AlignMode parse_align_mode(const std::string& name, bool reference_has_orientation) {
  if (name == "auto") {
    return reference_has_orientation ? AlignMode::kOrigin : AlignMode::kStartAttitude;
  }
  if (name == "origin") return AlignMode::kOrigin;
  if (name == "start-attitude") return AlignMode::kStartAttitude;
  if (name == "first-metres") return AlignMode::kFirstMetres;
  if (name == "se3") return AlignMode::kSe3;
  if (name == "sim3") return AlignMode::kSim3;
  if (name == "none") return AlignMode::kNone;
  throw_usage_error("alignment '" + name +
                    "' is not one of auto, origin, start-attitude, first-metres, se3, sim3, none");
}

const char* align_mode_name(AlignMode mode) {
  switch (mode) {
    case AlignMode::kOrigin:
      return "origin";
    case AlignMode::kStartAttitude:
      return "start-attitude";
    case AlignMode::kFirstMetres:
      return "first-metres";
    case AlignMode::kSe3:
      return "se3";
    case AlignMode::kSim3:
      return "sim3";
    case AlignMode::kNone:
      return "none";
  }
  return "?";
}

Eigen::Vector3d Alignment::apply(const Eigen::Vector3d& p) const {
  return scale * (rotation * p) + translation;
}

Eigen::Isometry3d Alignment::apply(const Eigen::Isometry3d& pose) const {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation * pose.rotation();
  out.translation() = apply(Eigen::Vector3d(pose.translation()));
  return out;
}

Alignment align_origin(const Eigen::Isometry3d& estimate_first,
                       const Eigen::Isometry3d& reference_first) {
  const Eigen::Isometry3d t = reference_first * estimate_first.inverse();
  Alignment a;
  a.mode = AlignMode::kOrigin;
  a.rotation = t.rotation();
  a.translation = t.translation();
  a.frames_used = 1;
  a.detail = "first pose onto the reference pose at the first matched frame";
  return a;
}

Alignment align_umeyama(const std::vector<Eigen::Vector3d>& estimate,
                        const std::vector<Eigen::Vector3d>& reference, bool with_scale) {
  if (estimate.size() != reference.size() || estimate.size() < 3) {
    throw Error(ErrorKind::kInput, "an SE(3)/Sim(3) fit needs at least 3 matched frames");
  }
  const Eigen::Matrix4d t = Eigen::umeyama(as_matrix(estimate), as_matrix(reference), with_scale);
  Alignment a;
  a.mode = with_scale ? AlignMode::kSim3 : AlignMode::kSe3;
  a.scale = with_scale ? t.block<3, 1>(0, 0).norm() : 1.0;
  a.rotation = t.block<3, 3>(0, 0) / a.scale;
  a.translation = t.block<3, 1>(0, 3);
  a.frames_used = estimate.size();
  a.detail = with_scale ? "Umeyama rotation, translation and scale on all matched positions"
                        : "Umeyama rotation and translation on all matched positions";
  return a;
}

Alignment align_yaw_translation(const std::vector<Eigen::Vector3d>& estimate,
                                const std::vector<Eigen::Vector3d>& reference) {
  const Eigen::Vector3d me = mean_of(estimate), mr = mean_of(reference);
  // 2-D Procrustes on the horizontal components: the angle maximising sum of r . R(yaw) e.
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Eigen::Vector3d e = estimate[i] - me, r = reference[i] - mr;
    dot += e.x() * r.x() + e.y() * r.y();
    cross += e.x() * r.y() - e.y() * r.x();
  }
  const double yaw = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  Alignment a;
  a.mode = AlignMode::kFirstMetres;
  a.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  a.translation = mr - a.rotation * me;
  a.frames_used = estimate.size();
  a.detail = "yaw + translation";
  return a;
}

Alignment align_first_metres(const std::vector<Eigen::Vector3d>& estimate,
                             const std::vector<Eigen::Vector3d>& reference,
                             const FirstMetresOptions& options) {
  if (estimate.empty() || estimate.size() != reference.size()) {
    throw Error(ErrorKind::kInternal, "align_first_metres: empty or mismatched input");
  }
  std::size_t n = 1;
  double length = 0.0;
  while (n < reference.size()) {
    const double step = (reference[n] - reference[n - 1]).norm();
    if (length + step > options.metres && length > 0.0) break;
    length += step;
    ++n;
  }
  const std::vector<Eigen::Vector3d> e(estimate.begin(), estimate.begin() + n);
  const std::vector<Eigen::Vector3d> r(reference.begin(), reference.begin() + n);
  Alignment a;
  if (length < options.min_length_m || n < 2) {
    a.translation = r.front() - e.front();
    a.detail = "translation only: the first " + metres(length) + " give no direction";
  } else if (n < 3 || rms_off_line(r) < options.straightness * length) {
    a = align_yaw_translation(e, r);
    a.detail = "yaw + translation on the first " + metres(length) +
               " (nearly straight, so roll about the path is unobservable)";
  } else {
    a = align_umeyama(e, r, false);
    a.detail = "SE(3) (Umeyama) on the first " + metres(length) + " (curved enough)";
  }
  a.mode = AlignMode::kFirstMetres;
  a.frames_used = n;
  return a;
}

}  // namespace lidar_slam
