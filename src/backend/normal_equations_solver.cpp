#include "normal_equations_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "cost_functors.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Ceres' defaults for Levenberg-Marquardt (ceres::Solver::Options), so that both minimisers
// take the same steps.
constexpr double kInitialRadius = 1e4;
constexpr double kMinDiagonal = 1e-6;
constexpr double kMaxDiagonal = 1e32;
constexpr double kMinRelativeDecrease = 1e-3;
constexpr double kFunctionTolerance = 1e-6;
constexpr double kGradientTolerance = 1e-10;
constexpr double kParameterTolerance = 1e-8;

/// rho(s) of a squared residual norm s and its slope, as Ceres' HuberLoss and CauchyLoss
/// define them, and Geman-McClure's c^2 s / (c^2 + s) (GemanMcClureLoss, pose_solver.cpp).
/// All have rho'' <= 0, for which Ceres' corrector reduces to scaling residual
/// and Jacobian by sqrt(rho'): iteratively reweighted least squares with weight rho'.
class RobustLoss {
 public:
  RobustLoss(const std::string& name, double scale) : c2_(scale * scale), c_(scale) {
    if (name == "none" || scale <= 0.0) {
      kind_ = Kind::kNone;
    } else if (name == "huber") {
      kind_ = Kind::kHuber;
    } else if (name == "cauchy") {
      kind_ = Kind::kCauchy;
    } else if (name == "geman_mcclure") {
      kind_ = Kind::kGemanMcClure;
    } else {
      throw Error(ErrorKind::kInput,
                  "unknown robust loss '" + name + "' (none | huber | cauchy | geman_mcclure)");
    }
  }

  double rho(double s) const {
    switch (kind_) {
      case Kind::kHuber:
        return s <= c2_ ? s : 2.0 * c_ * std::sqrt(s) - c2_;
      case Kind::kCauchy:
        return c2_ * std::log1p(s / c2_);
      case Kind::kGemanMcClure:
        return c2_ * s / (c2_ + s);
      case Kind::kNone:
        break;
    }
    return s;
  }

  double slope(double s) const {
    switch (kind_) {
      case Kind::kHuber:
        return s <= c2_ ? 1.0 : c_ / std::sqrt(s);
      case Kind::kCauchy:
        return 1.0 / (1.0 + s / c2_);
      case Kind::kGemanMcClure: {
        const double q = c2_ / (c2_ + s);
        return q * q;
      }
      case Kind::kNone:
        break;
    }
    return 1.0;
  }

 private:
  enum class Kind { kNone, kHuber, kCauchy, kGemanMcClure };
  Kind kind_ = Kind::kNone;
  double c2_, c_;
};

/// The robust cost 1/2 sum rho(|r|^2) at a pose, its gradient and Gauss-Newton matrix.
struct Linearisation {
  Matrix6 normal = Matrix6::Zero();  ///< sum rho' J^T J
  Vector6 gradient = Vector6::Zero();
  double cost = 0.0;
};

Linearisation linearise(const Pose6& x, const std::vector<LineMatch>& lines,
                        const std::vector<PlaneMatch>& planes, const RobustLoss& loss) {
  PoseCache pose;
  pose.update(x.data());
  Linearisation l;
  // Only the upper triangle is accumulated; it is mirrored at the end.
  for (const LineMatch& m : lines) {
    Eigen::Vector3d r;
    Eigen::Matrix<double, 3, 6, Eigen::RowMajor> j;
    line_residual(m, pose, r.data(), j.data());
    const double s = r.squaredNorm();
    const double w = loss.slope(s);
    l.cost += loss.rho(s);
    l.normal.triangularView<Eigen::Upper>() += w * (j.transpose() * j);
    l.gradient.noalias() += w * (j.transpose() * r);
  }
  for (const PlaneMatch& m : planes) {
    double r = 0.0;
    Vector6 j;
    plane_residual(m, pose, &r, j.data());
    const double s = r * r;
    const double w = loss.slope(s);
    l.cost += loss.rho(s);
    // By hand: Eigen's rankUpdate of one 6-vector goes through its general product code
    // and cost a third of the plane loop.
    for (int a = 0; a < 6; ++a) {
      const double wa = w * j[a];
      for (int b = a; b < 6; ++b) l.normal(a, b) += wa * j[b];
    }
    l.gradient.noalias() += (w * r) * j;
  }
  l.normal.triangularView<Eigen::StrictlyLower>() = l.normal.transpose();
  l.cost *= 0.5;
  return l;
}

/// The robust cost alone, summed as linearise sums it (the same floats): all that taking or
/// refusing the last step of a solve needs.
double robust_cost(const Pose6& x, const std::vector<LineMatch>& lines,
                   const std::vector<PlaneMatch>& planes, const RobustLoss& loss) {
  PoseCache pose;
  pose.update(x.data());
  double cost = 0.0;
  for (const LineMatch& m : lines) {
    Eigen::Vector3d r;
    line_residual(m, pose, r.data(), nullptr);
    cost += loss.rho(r.squaredNorm());
  }
  for (const PlaneMatch& m : planes) {
    double r = 0.0;
    plane_residual(m, pose, &r, nullptr);
    cost += loss.rho(r * r);
  }
  return 0.5 * cost;
}

/// The rows and columns of the free parameters.
Eigen::MatrixXd restrict(const Matrix6& m, const std::vector<int>& free) {
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) {
      out(a, b) = m(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
    }
  }
  return out;
}

Eigen::VectorXd restrict(const Vector6& v, const std::vector<int>& free) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(free.size()));
  for (std::size_t a = 0; a < free.size(); ++a) out[static_cast<Eigen::Index>(a)] = v[free[a]];
  return out;
}

}  // namespace

MinimiserResult minimise_on_normal_equations(const Pose6& start,
                                             const std::vector<LineMatch>& lines,
                                             const std::vector<PlaneMatch>& planes,
                                             const PoseSolveOptions& options) {
  const RobustLoss loss(options.robust_loss, options.robust_loss_scale);
  const std::vector<int>& free = options.free_parameters;
  MinimiserResult out;
  out.pose = start;
  Linearisation at = linearise(start, lines, planes, loss);
  double radius = kInitialRadius;
  double decrease_factor = 2.0;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const Eigen::MatrixXd h = restrict(at.normal, free);
    const Eigen::VectorXd g = restrict(at.gradient, free);
    if (!h.allFinite() || !g.allFinite()) break;
    if (g.lpNorm<Eigen::Infinity>() <= kGradientTolerance) break;
    Eigen::MatrixXd damped = h;
    for (Eigen::Index i = 0; i < h.rows(); ++i) {
      damped(i, i) += std::clamp(h(i, i), kMinDiagonal, kMaxDiagonal) / radius;
    }
    const Eigen::VectorXd step = damped.ldlt().solve(-g);
    if (!step.allFinite()) break;
    Pose6 candidate = out.pose;
    for (std::size_t a = 0; a < free.size(); ++a) {
      candidate[free[a]] += step[static_cast<Eigen::Index>(a)];
    }
    if (step.norm() <= kParameterTolerance * (out.pose.norm() + kParameterTolerance)) {
      break;
    }
    // After the last step only its cost is needed (a third of the linearisations of a
    // two-iteration mapping solve); the normal matrix handed on for the degeneracy check is
    // then the one before that step, as LeGO-LOAM checks degeneracy at the start of a solve.
    const bool last = iteration + 1 == options.max_iterations;
    Linearisation next;
    if (last) {
      next.cost = robust_cost(candidate, lines, planes, loss);
    } else {
      next = linearise(candidate, lines, planes, loss);
    }
    const double decrease = at.cost - next.cost;
    // As in Ceres, a step that changes the cost by less than the tolerance ends the solve
    // and is not taken.
    if (std::abs(decrease) <= kFunctionTolerance * at.cost) break;
    const double model_decrease = -(g.dot(step) + 0.5 * step.dot(h * step));
    const double quality = model_decrease > 0.0 ? decrease / model_decrease : -1.0;
    if (std::isfinite(next.cost) && quality > kMinRelativeDecrease) {
      out.pose = candidate;
      if (last) {
        at.cost = next.cost;
      } else {
        at = next;
      }
      radius /= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * quality - 1.0, 3));
      decrease_factor = 2.0;
    } else {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
    }
  }
  out.normal_matrix = restrict(at.normal, free);
  return out;
}

}  // namespace lidar_slam
