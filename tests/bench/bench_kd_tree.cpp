// Why the odometry has its own k-d tree (KdTree3): it against FLANN's single k-d tree (leaf
// size 15, exact search, what FeatureIndex used before) on what the odometry asks of it every
// scan: build a tree over the scan's ground less-flat points, then find the 10 + 3 + 1 nearest
// of each flat point of the next scan (FeatureSearches' question). Real KITTI features (needs the
// unpacked data).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <flann/flann.hpp>
#include <string>
#include <vector>

#include "lidar_slam/backend/kd_tree3.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/io/point_cloud_io.h"

namespace lidar_slam {
namespace {

struct Clouds {
  std::vector<Eigen::Vector3f> targets;  ///< frame 0's ground less-flat points
  std::vector<Eigen::Vector3f> queries;  ///< frame 1's flat points
};

const Clouds& clouds() {
  static const Clouds c = [] {
    Clouds out;
    const std::string dir =
        std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005/velodyne_points/data/";
    if (!std::filesystem::exists(dir + "0000000001.pcd")) return out;
    const Config config =
        load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml");
    const FrontEnd front_end(config);
    for (const FeaturePoint& f :
         front_end.process(read_pcd(dir + "0000000000.pcd")).features.less_flat) {
      if (f.ground) out.targets.push_back(f.p);
    }
    for (const FeaturePoint& f :
         front_end.process(read_pcd(dir + "0000000001.pcd")).features.flat) {
      out.queries.push_back(f.p);
    }
    return out;
  }();
  return c;
}

bool have_data(benchmark::State& state) {
  if (!clouds().targets.empty()) return true;
  state.SkipWithError("missing the KITTI drive: unpack the data first");
  return false;
}

/// The odometry's 10 candidates for LOAM's ring rules, 3 more kept for re-ranking and the
/// next one's distance as their bound.
constexpr int kNeighbours = 14;

std::vector<float> flann_coordinates(const std::vector<Eigen::Vector3f>& points) {
  std::vector<float> xyz;
  for (const Eigen::Vector3f& p : points) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  return xyz;
}

void BM_KdTreeBuildFlann(benchmark::State& state) {
  if (!have_data(state)) return;
  std::vector<float> xyz = flann_coordinates(clouds().targets);
  for (auto _ : state) {
    flann::Index<flann::L2_Simple<float>> index(
        flann::Matrix<float>(xyz.data(), clouds().targets.size(), 3),
        flann::KDTreeSingleIndexParams(15));
    index.buildIndex();
    benchmark::DoNotOptimize(index.size());
  }
  state.counters["points"] = static_cast<double>(clouds().targets.size());
}
BENCHMARK(BM_KdTreeBuildFlann)->Unit(benchmark::kMicrosecond);

void BM_KdTreeBuildOwn(benchmark::State& state) {
  if (!have_data(state)) return;
  for (auto _ : state) {
    const KdTree3 tree(clouds().targets);
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["points"] = static_cast<double>(clouds().targets.size());
}
BENCHMARK(BM_KdTreeBuildOwn)->Unit(benchmark::kMicrosecond);

void BM_KdTreeSearchFlann(benchmark::State& state) {
  if (!have_data(state)) return;
  std::vector<float> xyz = flann_coordinates(clouds().targets);
  flann::Index<flann::L2_Simple<float>> index(
      flann::Matrix<float>(xyz.data(), clouds().targets.size(), 3),
      flann::KDTreeSingleIndexParams(15));
  index.buildIndex();
  std::vector<int> indices(kNeighbours);
  std::vector<float> sq(kNeighbours);
  for (auto _ : state) {
    for (const Eigen::Vector3f& q : clouds().queries) {
      float query[3] = {q.x(), q.y(), q.z()};
      flann::Matrix<int> index_out(indices.data(), 1, kNeighbours);
      flann::Matrix<float> dist_out(sq.data(), 1, kNeighbours);
      index.knnSearch(flann::Matrix<float>(query, 1, 3), index_out, dist_out, kNeighbours,
                      flann::SearchParams(-1, 0.0F, true));
      benchmark::DoNotOptimize(indices.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(clouds().queries.size()));
}
BENCHMARK(BM_KdTreeSearchFlann)->Unit(benchmark::kMicrosecond);

void BM_KdTreeSearchOwn(benchmark::State& state) {
  if (!have_data(state)) return;
  const KdTree3 tree(clouds().targets);
  std::vector<int> indices;
  std::vector<float> sq;
  for (auto _ : state) {
    for (const Eigen::Vector3f& q : clouds().queries) {
      tree.nearest(q, kNeighbours, indices, sq);
      benchmark::DoNotOptimize(indices.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(clouds().queries.size()));
}
BENCHMARK(BM_KdTreeSearchOwn)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lidar_slam

BENCHMARK_MAIN();
