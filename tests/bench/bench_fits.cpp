// The eigen-decomposition behind every scan-to-map fit: a plane's normal or a line's
// direction from the covariance of its five or ten map neighbours, about 4,000 a frame on the
// simulated VLP-16 campus. Eigen's closed form (what the fits used before) against
// smallest_eigenpair / largest_eigenpair (symmetric_eigen3.h), on the same covariances.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <vector>

#include "lidar_slam/backend/symmetric_eigen3.h"

namespace lidar_slam {
namespace {

/// Covariances of 5-point patches of walls and ground, a few centimetres thick, and of
/// 5-point pieces of poles.
std::vector<Eigen::Matrix3d> neighbourhoods(bool lines) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Matrix3d> out;
  for (int i = 0; i < 4096; ++i) {
    const Eigen::Vector3d spread =
        lines ? Eigen::Vector3d(0.03, 0.03, 0.5) : Eigen::Vector3d(0.4, 0.3, 0.02);
    const Eigen::Matrix3d turn =
        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k = 0; k < 5; ++k) {
      points.push_back(turn * spread.cwiseProduct(Eigen::Vector3d(n(rng), n(rng), n(rng))));
      mean += points.back();
    }
    mean /= 5.0;
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) c += (p - mean) * (p - mean).transpose();
    out.push_back(c / 5.0);
  }
  return out;
}

void BM_Eigen3Direct(benchmark::State& state) {
  const bool lines = state.range(0) != 0;
  const std::vector<Eigen::Matrix3d> covariances = neighbourhoods(lines);
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(covariances[i++ & 4095]);
    benchmark::DoNotOptimize(solver.eigenvectors().col(lines ? 2 : 0).eval());
    benchmark::DoNotOptimize(solver.eigenvalues().eval());
  }
  state.SetLabel(lines ? "lines" : "planes");
}

void BM_Eigen3Extreme(benchmark::State& state) {
  const bool lines = state.range(0) != 0;
  const std::vector<Eigen::Matrix3d> covariances = neighbourhoods(lines);
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Matrix3d& c = covariances[i++ & 4095];
    benchmark::DoNotOptimize(lines ? largest_eigenpair(c) : smallest_eigenpair(c));
  }
  state.SetLabel(lines ? "lines" : "planes");
}

BENCHMARK(BM_Eigen3Direct)->Arg(0)->Arg(1);
BENCHMARK(BM_Eigen3Extreme)->Arg(0)->Arg(1);

}  // namespace
}  // namespace lidar_slam

BENCHMARK_MAIN();
