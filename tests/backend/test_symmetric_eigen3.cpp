#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "lidar_slam/backend/symmetric_eigen3.h"

namespace lidar_slam {
namespace {

/// R diag(values) R^T for a random rotation R: a matrix with known eigenpairs.
Eigen::Matrix3d rotated_diagonal(const Eigen::Vector3d& values, std::mt19937& rng,
                                 Eigen::Matrix3d* axes) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  *axes = q.toRotationMatrix();
  return *axes * values.asDiagonal() * axes->transpose();
}

/// Sine of the angle between two axes (either sign).
double sine_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm() / (a.norm() * b.norm());
}

/// The documented accuracy (symmetric_eigen3.h) with a margin of 100, for true eigenvalues v
/// (ascending): gaps are in units of the spread p, errors in units of p too.
struct Bounds {
  explicit Bounds(const Eigen::Vector3d& v) {
    const double mean = v.sum() / 3.0;
    p = std::sqrt((v.array() - mean).square().sum() / 6.0);
    low_gap = (v[1] - v[0]) / p;
    high_gap = (v[2] - v[1]) / p;
  }
  /// The extreme eigenvalue `gap` from the next.
  double value(double gap) const { return p * 1e-14 * (1.0 + 1.0 / gap); }
  /// The other two, when the extreme one is `gap` from them and they are `split` apart.
  double other(double gap, double split) const {
    return p * std::min(1e-14 * (1.0 + 1.0 / (gap * split)), 1e-5);
  }
  double angle(double gap) const { return 1e-14 * (1.0 + 1.0 / (gap * gap)); }
  double p, low_gap, high_gap;
};

TEST(SymmetricEigen3, KnownEigenpairsOfRotatedDiagonals) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    // From flat (a plane's covariance) and thin (a line's) to nearly round.
    Eigen::Vector3d v(u(rng) * u(rng), u(rng), 1.0 + u(rng));
    std::sort(v.data(), v.data() + 3);
    Eigen::Matrix3d axes;
    const Eigen::Matrix3d a = rotated_diagonal(v, rng, &axes);
    const std::optional<ExtremeEigenpair> low = smallest_eigenpair(a);
    const std::optional<ExtremeEigenpair> high = largest_eigenpair(a);
    ASSERT_TRUE(low && high) << trial;
    const Bounds b(v);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(low->values[i], v[i],
                  i == 0 ? b.value(b.low_gap) : b.other(b.low_gap, b.high_gap))
          << trial;
      EXPECT_NEAR(high->values[i], v[i],
                  i == 2 ? b.value(b.high_gap) : b.other(b.high_gap, b.low_gap))
          << trial;
    }
    EXPECT_NEAR(low->vector.norm(), 1.0, 1e-14);
    EXPECT_NEAR(high->vector.norm(), 1.0, 1e-14);
    EXPECT_LT(sine_between(low->vector, axes.col(0)), b.angle(b.low_gap)) << trial;
    EXPECT_LT(sine_between(high->vector, axes.col(2)), b.angle(b.high_gap)) << trial;
    EXPECT_LT((a * low->vector - low->values[0] * low->vector).norm(), 1e-12);
    EXPECT_LT((a * high->vector - high->values[2] * high->vector).norm(), 1e-12);
  }
}

TEST(SymmetricEigen3, AgreesWithEigensIterativeSolverOnPointCovariances) {
  // Covariances of five to ten map points far from the origin, as the scan-to-map fits see.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  int refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d centre(300.0 + n(rng), -200.0 + n(rng), 5.0 * n(rng));
    const Eigen::Vector3d spread(0.3 * std::abs(n(rng)), 0.3 * std::abs(n(rng)),
                                 0.01 * std::abs(n(rng)));
    const int count = 5 + trial % 6;
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i) {
      points.push_back(centre + spread.cwiseProduct(Eigen::Vector3d(n(rng), n(rng), n(rng))));
      mean += points.back();
    }
    mean /= count;
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) c += (p - mean) * (p - mean).transpose();
    c /= count;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> reference(c);
    const Eigen::Vector3d& v = reference.eigenvalues();
    const Bounds b(v);
    // Refused only when the eigenvector is not determined (with a margin for rounding).
    for (const bool smallest : {true, false}) {
      const std::optional<ExtremeEigenpair> pair =
          smallest ? smallest_eigenpair(c) : largest_eigenpair(c);
      const int extreme = smallest ? 0 : 2;
      const double gap = smallest ? b.low_gap : b.high_gap;
      const double split = smallest ? b.high_gap : b.low_gap;
      if (gap <= 2e-4) {
        refused += pair ? 0 : 1;
        continue;
      }
      ASSERT_TRUE(pair) << trial;
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(pair->values[i], v[i], i == extreme ? b.value(gap) : b.other(gap, split))
            << trial;
      }
      EXPECT_LT(sine_between(pair->vector, reference.eigenvectors().col(extreme)), b.angle(gap))
          << trial;
    }
  }
  EXPECT_LT(refused, 20);  // the comparison covered nearly every case
}

TEST(SymmetricEigen3, EndsOfTheCubicAreExact) {
  // A flat round patch: the smallest root is the end -2 of its interval (r = -1).
  const Eigen::Matrix3d flat = Eigen::Vector3d(2.0, 2.0, 0.0).asDiagonal();
  const std::optional<ExtremeEigenpair> normal = smallest_eigenpair(flat);
  ASSERT_TRUE(normal);
  EXPECT_NEAR(std::abs(normal->vector.z()), 1.0, 1e-15);
  EXPECT_NEAR(normal->values[0], 0.0, 1e-15);
  EXPECT_NEAR(normal->values[2], 2.0, 1e-15);
  // A perfect line: the largest root is the end 2 (r = 1).
  const Eigen::Matrix3d line = Eigen::Vector3d(0.0, 3.0, 0.0).asDiagonal();
  const std::optional<ExtremeEigenpair> direction = largest_eigenpair(line);
  ASSERT_TRUE(direction);
  EXPECT_NEAR(std::abs(direction->vector.y()), 1.0, 1e-15);
  EXPECT_NEAR(direction->values[2], 3.0, 1e-15);
}

TEST(SymmetricEigen3, UndeterminedEigenvectorsAreRefused) {
  // Round: every direction is an eigenvector.
  EXPECT_FALSE(smallest_eigenpair(Eigen::Matrix3d::Identity() * 4.0));
  EXPECT_FALSE(largest_eigenpair(Eigen::Matrix3d::Zero()));
  // The smallest repeated (a line's covariance): no normal, but a direction.
  const Eigen::Matrix3d line = Eigen::Vector3d(0.0, 0.0, 1.0).asDiagonal();
  EXPECT_FALSE(smallest_eigenpair(line));
  EXPECT_TRUE(largest_eigenpair(line));
  // The largest repeated (a round plane): a normal, but no direction.
  const Eigen::Matrix3d plane = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();
  EXPECT_TRUE(smallest_eigenpair(plane));
  EXPECT_FALSE(largest_eigenpair(plane));
  Eigen::Matrix3d broken = Eigen::Matrix3d::Identity();
  broken(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(smallest_eigenpair(broken));
  broken(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(largest_eigenpair(broken));
}

TEST(SymmetricEigen3, ReadsOnlyTheLowerTriangle) {
  Eigen::Matrix3d a;
  a << 3.0, 99.0, -7.0,  //
      0.5, 2.0, 42.0,    //
      0.25, -0.1, 1.0;
  Eigen::Matrix3d full = a.triangularView<Eigen::Lower>();
  full.triangularView<Eigen::StrictlyUpper>() = full.transpose();
  const std::optional<ExtremeEigenpair> from_lower = smallest_eigenpair(a);
  const std::optional<ExtremeEigenpair> from_full = smallest_eigenpair(full);
  ASSERT_TRUE(from_lower && from_full);
  EXPECT_EQ(from_lower->values, from_full->values);
  EXPECT_EQ(from_lower->vector, from_full->vector);
}

}  // namespace
}  // namespace lidar_slam
