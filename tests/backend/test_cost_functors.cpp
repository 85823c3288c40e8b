// The analytic Jacobians of the solver's residuals against automatic differentiation of
// transform_point, at poses away from zero.
#include "../../src/backend/cost_functors.h"

#include <ceres/autodiff_cost_function.h>
#include <gtest/gtest.h>

namespace lidar_slam {
namespace {

struct AutoPlane {
  PlaneMatch m;
  template <class T>
  bool operator()(const T* x, T* r) const {
    const T p[3] = {T(m.point.x()), T(m.point.y()), T(m.point.z())};
    T q[3];
    transform_point(x, p, q);
    r[0] = m.weight * (m.normal.x() * q[0] + m.normal.y() * q[1] + m.normal.z() * q[2] + m.offset);
    return true;
  }
};

struct AutoLine {
  LineMatch m;
  template <class T>
  bool operator()(const T* x, T* r) const {
    const T p[3] = {T(m.point.x()), T(m.point.y()), T(m.point.z())};
    T q[3];
    transform_point(x, p, q);
    const T d[3] = {q[0] - m.on_line.x(), q[1] - m.on_line.y(), q[2] - m.on_line.z()};
    const Eigen::Vector3d& u = m.direction;
    r[0] = u.y() * d[2] - u.z() * d[1];
    r[1] = u.z() * d[0] - u.x() * d[2];
    r[2] = u.x() * d[1] - u.y() * d[0];
    return true;
  }
};

template <int N>
void expect_same(const ceres::CostFunction& a, const ceres::CostFunction& b, const Pose6& x) {
  const double* params[] = {x.data()};
  double ra[N], rb[N], ja[N * 6], jb[N * 6];
  double* jas[] = {ja};
  double* jbs[] = {jb};
  ASSERT_TRUE(a.Evaluate(params, ra, jas));
  ASSERT_TRUE(b.Evaluate(params, rb, jbs));
  for (int i = 0; i < N; ++i) EXPECT_NEAR(ra[i], rb[i], 1e-12) << "residual " << i;
  for (int i = 0; i < N * 6; ++i) EXPECT_NEAR(ja[i], jb[i], 1e-12) << "jacobian entry " << i;
}

const Pose6 kPoses[] = {
    (Pose6() << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0).finished(),
    (Pose6() << 0.05, -0.12, 2.3, 4.0, -1.5, 0.3).finished(),
    (Pose6() << -0.4, 0.7, -3.0, -20.0, 8.0, -2.0).finished(),
};

TEST(CostFunctors, PlaneJacobianMatchesAutomaticDifferentiation) {
  PlaneMatch m;
  m.point = {3.0, -7.0, 1.5};
  m.normal = Eigen::Vector3d(0.2, 0.3, 0.9).normalized();
  m.offset = -0.8;
  m.weight = 10.0;
  PoseCache cache;
  const PointToPlaneCost analytic(m, cache);
  const ceres::AutoDiffCostFunction<AutoPlane, 1, 6> automatic(new AutoPlane{m});
  for (const Pose6& x : kPoses) expect_same<1>(analytic, automatic, x);
}

TEST(CostFunctors, LineJacobianMatchesAutomaticDifferentiation) {
  LineMatch m;
  m.point = {-4.0, 2.0, 0.5};
  m.on_line = {1.0, 1.0, 1.0};
  m.direction = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  PoseCache cache;
  const PointToLineCost analytic(m, cache);
  const ceres::AutoDiffCostFunction<AutoLine, 3, 6> automatic(new AutoLine{m});
  for (const Pose6& x : kPoses) expect_same<3>(analytic, automatic, x);
}

TEST(CostFunctors, SharedCacheFollowsThePose) {
  PlaneMatch m;
  m.point = {1.0, 0.0, 0.0};
  m.normal = {1.0, 0.0, 0.0};
  PoseCache cache;
  const PointToPlaneCost cost(m, cache);
  Pose6 x = Pose6::Zero();
  const double* params[] = {x.data()};
  double r = 0.0;
  ASSERT_TRUE(cost.Evaluate(params, &r, nullptr));
  EXPECT_NEAR(r, 1.0, 1e-15);
  x[pose6::kYaw] = M_PI / 2;  // the point turns onto +y: no longer in front of the plane
  ASSERT_TRUE(cost.Evaluate(params, &r, nullptr));
  EXPECT_NEAR(r, 0.0, 1e-15);
}

}  // namespace
}  // namespace lidar_slam
