#pragma once
// How a trajectory (in its own world frame, starting at the origin) is put into the
// reference's frame before errors are measured. The mode changes the numbers, so it is written
// into every result.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace lidar_slam {

enum class AlignMode {
  kOrigin,         ///< first pose onto the reference's first pose (needs its orientation)
  kStartAttitude,  ///< start pinned on the first fix, rotation from the first stretch
  kFirstMetres,    ///< fit on the first N metres of path: SE(3), or yaw + translation
  kSe3,            ///< Umeyama rotation + translation on all positions
  kSim3,           ///< Umeyama with scale on all positions
  kNone,           ///< none: both in their own frames, as given (evo's default)
};

/// origin | start-attitude | first-metres | se3 | sim3 | none; auto -> origin when the reference
/// has orientation, start-attitude otherwise. Throws a usage Error on an unknown name.
AlignMode parse_align_mode(const std::string& name, bool reference_has_orientation);
const char* align_mode_name(AlignMode mode);

/// p -> scale * rotation * p + translation (rotation also turns orientations).
struct Alignment {
  AlignMode mode = AlignMode::kOrigin;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
  std::size_t frames_used = 0;
  /// What was fitted and why, e.g. "yaw + translation on the first 10.0 m (nearly straight)".
  std::string detail;

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const;
  Eigen::Isometry3d apply(const Eigen::Isometry3d& pose) const;
};

/// T_ref_first * T_est_first^-1: the start pose coincides exactly, orientation included.
Alignment align_origin(const Eigen::Isometry3d& estimate_first,
                       const Eigen::Isometry3d& reference_first);
/// Least-squares rotation + translation (+ scale) of `estimate` onto `reference` via
/// Eigen::umeyama. Needs at least 3 non-collinear points for a unique rotation.
Alignment align_umeyama(const std::vector<Eigen::Vector3d>& estimate,
                        const std::vector<Eigen::Vector3d>& reference, bool with_scale);
/// Rotation about z only, plus translation: well posed on a straight path, where the roll
/// about the direction of travel is unobservable from positions.
Alignment align_yaw_translation(const std::vector<Eigen::Vector3d>& estimate,
                                const std::vector<Eigen::Vector3d>& reference);

struct FirstMetresOptions {
  double metres = 10.0;
  /// The prefix counts as straight when its RMS distance from the best-fit line is below this
  /// fraction of its length; then yaw + translation is fitted instead of SE(3).
  double straightness = 0.02;
  /// Below this path length there is no direction to fit: translation only.
  double min_length_m = 0.5;
};

/// Fits on the prefix of matched frames whose reference path length is within `metres`
/// (all frames when the path is shorter).
Alignment align_first_metres(const std::vector<Eigen::Vector3d>& estimate,
                             const std::vector<Eigen::Vector3d>& reference,
                             const FirstMetresOptions& options);

}  // namespace lidar_slam
