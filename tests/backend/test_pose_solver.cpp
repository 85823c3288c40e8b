// The two minimisers of solve_pose, Ceres and the hand-written normal-equations one, on
// problems with a known answer: they must land on the same pose, project out the same weak
// directions and agree with the truth.
#include "lidar_slam/backend/pose_solver.h"

#include <gtest/gtest.h>

#include <random>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

const Pose6 kTruth = (Pose6() << 0.02, -0.015, 0.08, 0.31, -0.12, 0.05).finished();

/// Matches of points seen from kTruth against planes and lines of a world of three wall
/// directions and the ground, with noise and a share of wrong correspondences. `walls`
/// false leaves only the ground: x, y and yaw are then unconstrained.
struct Problem {
  std::vector<LineMatch> lines;
  std::vector<PlaneMatch> planes;
};

Problem make_problem(bool walls, double noise, double outlier_share, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::normal_distribution<double> n(0.0, noise);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Isometry3d truth = to_isometry(kTruth);
  const Eigen::Isometry3d to_sensor = truth.inverse();
  Problem p;
  std::vector<Eigen::Vector3d> normals = {Eigen::Vector3d::UnitZ()};
  if (walls) {
    normals.push_back(Eigen::Vector3d(1.0, 0.2, 0.0).normalized());
    normals.push_back(Eigen::Vector3d(-0.3, 1.0, 0.05).normalized());
  }
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d& normal = normals[static_cast<std::size_t>(i) % normals.size()];
    const double offset = -1.5 + 0.01 * i;
    // A world point on the plane, seen by the sensor.
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    w -= (normal.dot(w) + offset) * normal;
    PlaneMatch m;
    m.point = to_sensor * w + Eigen::Vector3d(n(rng), n(rng), n(rng));
    m.normal = normal;
    m.offset = unit(rng) < outlier_share ? offset + 1.0 : offset;
    p.planes.push_back(m);
  }
  if (walls) {
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector3d on_line(u(rng), u(rng), 0.0);
      const Eigen::Vector3d direction = Eigen::Vector3d(0.05 * (i % 3), 0.02, 1.0).normalized();
      LineMatch m;
      m.point = to_sensor * (on_line + u(rng) * 0.1 * direction) +
                Eigen::Vector3d(n(rng), n(rng), n(rng));
      m.on_line = unit(rng) < outlier_share ? on_line + Eigen::Vector3d(0.8, 0.0, 0.0) : on_line;
      m.direction = direction;
      p.lines.push_back(m);
    }
  }
  return p;
}

PoseSolveOptions options(const std::string& solver, const std::string& loss) {
  PoseSolveOptions o;
  o.solver = solver;
  o.robust_loss = loss;
  o.robust_loss_scale = 0.1;
  o.max_iterations = 20;
  o.degeneracy_eigenvalue = 10.0;
  return o;
}

TEST(PoseSolver, BothMinimisersFindTheTruthWithEveryLoss) {
  const Problem p = make_problem(true, 0.0, 0.0, 1);
  for (const std::string loss : {"none", "huber", "cauchy", "geman_mcclure"}) {
    for (const std::string solver : {"ceres", "normal_equations"}) {
      const PoseSolveResult r = solve_pose(Pose6::Zero(), p.lines, p.planes, options(solver, loss));
      ASSERT_TRUE(r.finite);
      EXPECT_EQ(r.weak_directions, 0);
      EXPECT_LT((r.pose - kTruth).norm(), 1e-7) << solver << " " << loss;
    }
  }
}

TEST(PoseSolver, MinimisersAgreeOnNoisyProblemsWithOutliers) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const Problem p = make_problem(true, 0.02, 0.1, seed);
    for (const std::string loss : {"huber", "cauchy", "geman_mcclure"}) {
      const PoseSolveResult a =
          solve_pose(Pose6::Zero(), p.lines, p.planes, options("ceres", loss));
      const PoseSolveResult b =
          solve_pose(Pose6::Zero(), p.lines, p.planes, options("normal_equations", loss));
      EXPECT_LT((a.pose - b.pose).norm(), 1e-6) << "seed " << seed << " " << loss;
      // The robust loss keeps the wrong tenth from pulling the pose far.
      EXPECT_LT((b.pose.tail<3>() - kTruth.tail<3>()).norm(), 0.02) << "seed " << seed;
    }
  }
}

TEST(PoseSolver, FewIterationsTakeTheSameSteps) {
  // Mapping runs two iterations per association: the iterates, not only the optimum, match.
  const Problem p = make_problem(true, 0.02, 0.1, 7);
  for (int iterations = 1; iterations <= 3; ++iterations) {
    PoseSolveOptions a = options("ceres", "huber");
    PoseSolveOptions b = options("normal_equations", "huber");
    a.max_iterations = b.max_iterations = iterations;
    const Pose6 start = kTruth + (Pose6() << 0.01, -0.01, 0.02, 0.2, -0.1, 0.05).finished();
    const PoseSolveResult ra = solve_pose(start, p.lines, p.planes, a);
    const PoseSolveResult rb = solve_pose(start, p.lines, p.planes, b);
    EXPECT_LT((ra.pose - rb.pose).norm(), 1e-6) << iterations << " iterations";
  }
}

TEST(PoseSolver, SubsetOfParametersStaysFixed) {
  // The odometry's first step: only [roll, pitch, z] move, from the ground.
  const Problem p = make_problem(false, 0.0, 0.0, 3);
  for (const std::string solver : {"ceres", "normal_equations"}) {
    PoseSolveOptions o = options(solver, "huber");
    o.free_parameters = {pose6::kRoll, pose6::kPitch, pose6::kZ};
    const PoseSolveResult r = solve_pose(Pose6::Zero(), {}, p.planes, o);
    EXPECT_NEAR(r.pose[pose6::kYaw], 0.0, 0.0) << solver;
    EXPECT_NEAR(r.pose[pose6::kX], 0.0, 0.0) << solver;
    EXPECT_NEAR(r.pose[pose6::kY], 0.0, 0.0) << solver;
    EXPECT_EQ(r.weak_directions, 0) << solver;
    // Ground alone fixes its normal's tilt and offset; yaw, x and y were held at zero, which
    // is not the truth, so the remaining three are only close to it.
    EXPECT_NEAR(r.pose[pose6::kZ], kTruth[pose6::kZ], 0.05) << solver;
  }
}

TEST(PoseSolver, GroundOnlyLeavesThreeWeakDirectionsUnmoved) {
  const Problem p = make_problem(false, 0.01, 0.0, 4);
  const Pose6 start = (Pose6() << 0.0, 0.0, 0.1, 0.5, 0.5, 0.0).finished();
  for (const std::string solver : {"ceres", "normal_equations"}) {
    const PoseSolveResult r = solve_pose(start, {}, p.planes, options(solver, "huber"));
    EXPECT_EQ(r.weak_directions, 3) << solver;
    // Sliding along the ground or turning about its normal changes no residual.
    EXPECT_NEAR(r.pose[pose6::kX], start[pose6::kX], 1e-9) << solver;
    EXPECT_NEAR(r.pose[pose6::kY], start[pose6::kY], 1e-9) << solver;
    EXPECT_NEAR(r.pose[pose6::kYaw], start[pose6::kYaw], 1e-9) << solver;
  }
}

TEST(PoseSolver, UnknownSolverOrLossIsAnError) {
  const Problem p = make_problem(true, 0.0, 0.0, 1);
  EXPECT_THROW(solve_pose(Pose6::Zero(), p.lines, p.planes, options("gauss", "huber")), Error);
  EXPECT_THROW(solve_pose(Pose6::Zero(), p.lines, p.planes, options("normal_equations", "l1")),
               Error);
}

TEST(PoseSolver, NoMatchesKeepTheStart) {
  const Pose6 start = kTruth;
  for (const std::string solver : {"ceres", "normal_equations"}) {
    const PoseSolveResult r = solve_pose(start, {}, {}, options(solver, "huber"));
    EXPECT_EQ(r.pose, start);
    EXPECT_TRUE(r.finite);
  }
}

}  // namespace
}  // namespace lidar_slam
