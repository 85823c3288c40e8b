#include "lidar_slam/backend/pose_solver.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <deque>
#include <memory>

#include "cost_functors.h"
#include "lidar_slam/backend/degeneracy.h"
#include "lidar_slam/common/error.h"
#include "normal_equations_solver.h"

namespace lidar_slam {
namespace {

/// rho(s) = c^2 s / (c^2 + s): a residual far beyond c pulls with a weight falling as
/// (c^2 / s)^2, so a cluster that does not fit the static map stops steering the pose
/// instead of pulling with Huber's constant force (KISS-ICP's kernel). Ceres has none.
class GemanMcClureLoss final : public ceres::LossFunction {
 public:
  explicit GemanMcClureLoss(double scale) : c2_(scale * scale) {}
  void Evaluate(double s, double rho[3]) const override {
    const double d = c2_ + s;
    rho[0] = c2_ * s / d;
    rho[1] = c2_ * c2_ / (d * d);
    rho[2] = -2.0 * rho[1] / d;
  }

 private:
  double c2_;
};

std::unique_ptr<ceres::LossFunction> make_loss(const std::string& name, double scale) {
  if (name == "none" || scale <= 0.0) return nullptr;
  if (name == "huber") return std::make_unique<ceres::HuberLoss>(scale);
  if (name == "cauchy") return std::make_unique<ceres::CauchyLoss>(scale);
  if (name == "geman_mcclure") return std::make_unique<GemanMcClureLoss>(scale);
  throw Error(ErrorKind::kInput,
              "unknown robust loss '" + name + "' (none | huber | cauchy | geman_mcclure)");
}

/// J^T J over the free parameters, from Ceres' Jacobian at the current parameter values.
Eigen::MatrixXd normal_matrix(ceres::Problem& problem, const std::vector<int>& free) {
  ceres::CRSMatrix jacobian;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &jacobian);
  const int n = static_cast<int>(free.size());
  // With a SubsetManifold the Jacobian has the tangent-space columns (free parameters in
  // order); without one it has all six.
  std::vector<int> column_of(static_cast<std::size_t>(jacobian.num_cols), -1);
  for (int c = 0; c < jacobian.num_cols; ++c) {
    if (jacobian.num_cols == n) {
      column_of[static_cast<std::size_t>(c)] = c;
    } else {
      const auto it = std::find(free.begin(), free.end(), c);
      if (it != free.end())
        column_of[static_cast<std::size_t>(c)] = static_cast<int>(it - free.begin());
    }
  }
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd row(n);
  for (int r = 0; r < jacobian.num_rows; ++r) {
    row.setZero();
    for (int k = jacobian.rows[static_cast<std::size_t>(r)];
         k < jacobian.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      const int c = column_of[static_cast<std::size_t>(jacobian.cols[static_cast<std::size_t>(k)])];
      if (c >= 0) row[c] = jacobian.values[static_cast<std::size_t>(k)];
    }
    jtj.noalias() += row * row.transpose();
  }
  return jtj;
}

/// Ceres' solution before the degeneracy projection, and J^T J there.
MinimiserResult minimise_with_ceres(const Pose6& start, const std::vector<LineMatch>& lines,
                                    const std::vector<PlaneMatch>& planes,
                                    const PoseSolveOptions& options) {
  MinimiserResult out;
  out.pose = start;
  std::unique_ptr<ceres::LossFunction> loss =
      make_loss(options.robust_loss, options.robust_loss_scale);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  // The cost functions live in two deques (a few allocations instead of one per residual;
  // Ceres' cost functions cannot be moved); declared before the problem, they outlive it, as
  // does the pose cache they point at.
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  PoseCache cache;
  std::deque<PointToLineCost> line_costs;
  for (const LineMatch& m : lines) line_costs.emplace_back(m, cache);
  std::deque<PointToPlaneCost> plane_costs;
  for (const PlaneMatch& m : planes) plane_costs.emplace_back(m, cache);
  ceres::Problem problem(problem_options);
  problem.AddParameterBlock(out.pose.data(), 6);
  for (PointToLineCost& c : line_costs) problem.AddResidualBlock(&c, loss.get(), out.pose.data());
  for (PointToPlaneCost& c : plane_costs) problem.AddResidualBlock(&c, loss.get(), out.pose.data());
  std::vector<int> fixed;
  for (int i = 0; i < 6; ++i) {
    if (std::find(options.free_parameters.begin(), options.free_parameters.end(), i) ==
        options.free_parameters.end()) {
      fixed.push_back(i);
    }
  }
  if (!fixed.empty()) problem.SetManifold(out.pose.data(), new ceres::SubsetManifold(6, fixed));

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.num_threads = 1;  // determinism
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  if (out.pose.allFinite()) out.normal_matrix = normal_matrix(problem, options.free_parameters);
  return out;
}

}  // namespace

PoseSolveResult solve_pose(const Pose6& start, const std::vector<LineMatch>& lines,
                           const std::vector<PlaneMatch>& planes, const PoseSolveOptions& options) {
  PoseSolveResult result;
  result.pose = start;
  if (lines.empty() && planes.empty()) return result;
  if (options.solver != "ceres" && options.solver != "normal_equations") {
    throw Error(ErrorKind::kInput,
                "unknown pose solver '" + options.solver + "' (ceres | normal_equations)");
  }
  const MinimiserResult solved = options.solver == "ceres"
                                     ? minimise_with_ceres(start, lines, planes, options)
                                     : minimise_on_normal_equations(start, lines, planes, options);
  if (!solved.pose.allFinite()) {
    result.finite = false;
    return result;
  }
  const DegeneracyCheck check =
      check_degeneracy(solved.normal_matrix, options.degeneracy_eigenvalue);
  result.weak_directions = check.weak_directions;
  const auto n = static_cast<Eigen::Index>(options.free_parameters.size());
  Eigen::VectorXd delta(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int p = options.free_parameters[static_cast<std::size_t>(i)];
    delta[i] = solved.pose[p] - start[p];
  }
  delta = check.projection * delta;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int p = options.free_parameters[static_cast<std::size_t>(i)];
    result.pose[p] = start[p] + delta[i];
  }
  result.finite = result.pose.allFinite();
  if (!result.finite) result.pose = start;
  return result;
}

}  // namespace lidar_slam
