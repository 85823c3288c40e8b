#include "lidar_slam/backend/two_step_odometry.h"

#include <cmath>
#include <functional>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose_solver.h"

namespace lidar_slam {
namespace {

constexpr double kDeg = M_PI / 180.0;
// LeGO-LOAM's convergence test: 0.1 deg and 0.1 cm per iteration.
constexpr double kAngleTolerance = 0.1 * kDeg;
constexpr double kTranslationTolerance = 0.001;

bool converged(const Pose6& a, const Pose6& b) {
  return (a.head<3>() - b.head<3>()).norm() < kAngleTolerance &&
         (a.tail<3>() - b.tail<3>()).norm() < kTranslationTolerance;
}

PoseSolveResult solve_matches(const Pose6& x, const std::vector<PlaneMatch>& planes,
                              const PoseSolveOptions& options) {
  return solve_pose(x, {}, planes, options);
}
PoseSolveResult solve_matches(const Pose6& x, const std::vector<LineMatch>& lines,
                              const PoseSolveOptions& options) {
  return solve_pose(x, lines, {}, options);
}

struct StepOutcome {
  Pose6 pose;
  int residuals = 0;
  int weak_directions = 0;
  bool kept_prior = false;
  bool fell_back = false;
};

/// Alternates correspondence search and a few LM iterations, as LOAM re-associates every few
/// iterations; only the `free` parameters move.
template <class Associate>
StepOutcome run_step(const Pose6& start, const std::vector<int>& free,
                     const OdometryOptions& options, Associate associate) {
  StepOutcome out;
  out.pose = start;
  PoseSolveOptions solve;
  solve.free_parameters = free;
  solve.max_iterations = options.reassociate_every;
  solve.robust_loss = options.robust_loss;
  solve.robust_loss_scale = options.robust_loss_scale;
  solve.solver = options.solver;
  solve.degeneracy_eigenvalue = options.degeneracy_eigenvalue;
  const int rounds =
      (options.max_iterations + options.reassociate_every - 1) / options.reassociate_every;
  for (int round = 0; round < rounds; ++round) {
    const auto matches = associate(out.pose);
    out.residuals = static_cast<int>(matches.size());
    if (out.residuals < options.min_residuals) {
      out.kept_prior = round == 0;
      break;
    }
    const PoseSolveResult r = solve_matches(out.pose, matches, solve);
    if (!r.finite) {
      out.fell_back = true;
      out.pose = start;
      break;
    }
    out.weak_directions = r.weak_directions;
    const Pose6 previous = out.pose;
    out.pose = r.pose;
    if (converged(previous, out.pose)) break;
  }
  return out;
}

}  // namespace

OdometryResult TwoStepOdometry::register_scan(const Features& features,
                                              const Eigen::Isometry3d& prior) {
  OdometryResult result = estimate(features, prior);
  keep_as_reference(features);
  return result;
}

OdometryResult TwoStepOdometry::estimate(const Features& features,
                                         const Eigen::Isometry3d& prior) const {
  OdometryResult result;
  if (has_last_) {
    const ScanMatchOptions match{options_.nearest_sq_dist, 2, 10};
    const Pose6 start = to_pose6(is_finite(prior) ? prior : Eigen::Isometry3d::Identity());
    if (last_surfaces_.size() < 100 || last_edges_.size() < 10) {
      // LeGO-LOAM skips the update when the previous scan is this poor.
      result.kept_prior = true;
      result.motion = to_isometry(start);
    } else {
      FeatureSearches surfaces(last_surfaces_, features.flat.size(), match.candidates,
                               options_.reuse_searches);
      FeatureSearches edge_lines(last_edges_, features.sharp.size(), match.candidates,
                                 options_.reuse_searches);
      const StepOutcome ground = run_step(
          start, {pose6::kRoll, pose6::kPitch, pose6::kZ}, options_,
          [&](const Pose6& x) { return match_planes_scan(features.flat, x, surfaces, match); });
      const StepOutcome edges = run_step(
          ground.pose, {pose6::kYaw, pose6::kX, pose6::kY}, options_,
          [&](const Pose6& x) { return match_edges_scan(features.sharp, x, edge_lines, match); });
      result.plane_residuals = ground.residuals;
      result.edge_residuals = edges.residuals;
      result.weak_directions = ground.weak_directions + edges.weak_directions;
      result.kept_prior = ground.kept_prior || edges.kept_prior;
      result.fell_back = ground.fell_back || edges.fell_back;
      result.motion = to_isometry(edges.pose);
    }
    if (!is_finite(result.motion)) {
      result.fell_back = true;
      result.motion = to_isometry(start);
    }
  }
  return result;
}

void TwoStepOdometry::keep_as_reference(const Features& features) {
  // The k-d trees of this scan are built once and serve as the next scan's targets.
  last_edges_ = FeatureIndex(features.less_sharp);
  // Step 1 matches ground flats only, so only ground points can be their planes.
  FeatureCloud ground;
  for (const FeaturePoint& f : features.less_flat) {
    if (f.ground) ground.push_back(f);
  }
  last_surfaces_ = FeatureIndex(ground);
  has_last_ = true;
}

}  // namespace lidar_slam
