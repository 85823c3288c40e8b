// One pose solve as scan-to-map matching runs it (two Levenberg-Marquardt iterations over a
// few thousand plane and line residuals, Huber loss), by Ceres and by the hand-written
// normal-equations minimiser that takes the same steps (tests/backend/test_pose_solver.cpp).
// The sizes are those measured per association on the simulated VLP-16 campus (about 800
// lines and 2,000 planes) and on KITTI (about 3,000 and 6,000).
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "lidar_slam/backend/pose_solver.h"

namespace lidar_slam {
namespace {

struct Matches {
  std::vector<LineMatch> lines;
  std::vector<PlaneMatch> planes;
};

/// Points seen from a known pose on planes of four directions and on near-vertical lines,
/// 2 cm noise, one in ten matched to a wrong feature.
Matches make_matches(int lines, int planes) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-25.0, 25.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Pose6 truth;
  truth << 0.01, -0.02, 0.3, 1.0, -0.5, 0.1;
  const Eigen::Isometry3d to_sensor = to_isometry(truth).inverse();
  const Eigen::Vector3d normals[] = {
      Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1.0, 0.1, 0.0).normalized(),
      Eigen::Vector3d(-0.2, 1.0, 0.0).normalized(), Eigen::Vector3d(0.7, 0.7, 0.1).normalized()};
  const auto jitter = [&] { return Eigen::Vector3d(noise(rng), noise(rng), noise(rng)); };
  Matches m;
  for (int i = 0; i < planes; ++i) {
    const Eigen::Vector3d& n = normals[i % 4];
    const double offset = u(rng);
    Eigen::Vector3d w(u(rng), u(rng), u(rng));
    w -= (n.dot(w) + offset) * n;
    m.planes.push_back({to_sensor * w + jitter(), n, unit(rng) < 0.1 ? offset + 0.5 : offset,
                        i % 4 == 0 ? 10.0 : 1.0});
  }
  for (int i = 0; i < lines; ++i) {
    const Eigen::Vector3d on(u(rng), u(rng), 0.0);
    const Eigen::Vector3d d = Eigen::Vector3d(0.02 * (i % 5), 0.03, 1.0).normalized();
    const Eigen::Vector3d wrong =
        unit(rng) < 0.1 ? Eigen::Vector3d(0.4, 0.0, 0.0) : Eigen::Vector3d::Zero();
    m.lines.push_back({to_sensor * (on + 2.0 * unit(rng) * d) + jitter(), on + wrong, d});
  }
  return m;
}

void solve(benchmark::State& state, const std::string& solver) {
  const Matches m =
      make_matches(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  PoseSolveOptions options;
  options.solver = solver;
  options.max_iterations = 2;
  options.robust_loss_scale = 0.05;
  options.degeneracy_eigenvalue = 100.0;
  Pose6 start;
  start << 0.0, 0.0, 0.29, 0.9, -0.45, 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_pose(start, m.lines, m.planes, options));
  }
  state.counters["residuals"] = static_cast<double>(m.lines.size() + m.planes.size());
}

void BM_PoseSolveCeres(benchmark::State& state) { solve(state, "ceres"); }
void BM_PoseSolveNormalEquations(benchmark::State& state) { solve(state, "normal_equations"); }

BENCHMARK(BM_PoseSolveCeres)->Args({800, 2000})->Args({3000, 6000})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PoseSolveNormalEquations)
    ->Args({800, 2000})
    ->Args({3000, 6000})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lidar_slam

BENCHMARK_MAIN();
