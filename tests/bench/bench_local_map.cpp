// The local map's two costs on real KITTI keyframes: keeping it current as keyframes arrive,
// and the k-NN queries of scan-to-map matching. VoxelNeighbours (hand-written, incremental) is
// measured against what it replaced: a k-d tree (FeatureIndex; a FLANN tree then, KdTree3 now,
// which builds twice as fast: bench_kd_tree) rebuilt over the whole de-duplicated map after
// every keyframe.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <unordered_set>
#include <vector>

#include "../backend/pcl_voxel_grid.h"
#include "lidar_slam/backend/feature_index.h"
#include "lidar_slam/backend/voxel_filter.h"
#include "lidar_slam/backend/voxel_neighbours.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/io/frame_source.h"

namespace lidar_slam {
namespace {

constexpr int kWindow = 30;  // keyframes in the local map

/// Surface clouds of the drive's first frames in the world frame (poses 0.45 m apart along x,
/// close to the drive's own spacing), thinned as the map thins them.
const std::vector<std::vector<Eigen::Vector3f>>& keyframes() {
  static const std::vector<std::vector<Eigen::Vector3f>> clouds = [] {
    std::vector<std::vector<Eigen::Vector3f>> out;
    const Config config =
        load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml");
    const FrameSource source =
        FrameSource::open(std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005");
    const FrontEnd front_end(config);
    for (std::size_t k = 0; k < std::min<std::size_t>(source.size(), 2 * kWindow); ++k) {
      std::vector<Eigen::Vector3f> s =
          positions(front_end.process(source.read(k)).features.less_flat);
      for (Eigen::Vector3f& p : s) p.x() += 0.45F * static_cast<float>(k);
      out.push_back(voxel_filter(s, config.mapping.surf_leaf));
    }
    return out;
  }();
  return clouds;
}

std::uint64_t leaf_key(const Eigen::Vector3f& p, double leaf) {
  const auto c = [&](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / leaf)) + (1 << 20)) &
           0x1FFFFF;
  };
  return c(p.x()) | (c(p.y()) << 21) | (c(p.z()) << 42);
}

/// The former LocalMap::update: newest first, one point per leaf voxel, a new k-d tree.
FeatureIndex rebuild(const std::vector<std::vector<Eigen::Vector3f>>& clouds, std::size_t newest,
                     double leaf) {
  std::unordered_set<std::uint64_t> taken;
  std::vector<Eigen::Vector3f> map;
  for (std::size_t k = newest + 1; k-- > 0 && newest - k < static_cast<std::size_t>(kWindow);) {
    for (const Eigen::Vector3f& p : clouds[k]) {
      if (taken.insert(leaf_key(p, leaf)).second) map.push_back(p);
    }
  }
  return FeatureIndex(map);
}

void BM_MapUpdateKdTreeRebuild(benchmark::State& state) {
  const auto& clouds = keyframes();
  if (clouds.size() < 2 * kWindow) return state.SkipWithError("no KITTI data");
  std::size_t k = kWindow;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rebuild(clouds, k, 0.8));
    k = k + 1 < clouds.size() ? k + 1 : kWindow;
  }
  state.SetLabel("per keyframe, 30-keyframe map");
}
BENCHMARK(BM_MapUpdateKdTreeRebuild)->Unit(benchmark::kMillisecond);

void BM_MapUpdateVoxelIncremental(benchmark::State& state) {
  const auto& clouds = keyframes();
  if (clouds.size() < 2 * kWindow) return state.SkipWithError("no KITTI data");
  VoxelNeighbours map(0.8, 1.0);
  for (int k = 0; k < kWindow; ++k) map.insert(clouds[static_cast<std::size_t>(k)], k);
  std::size_t k = kWindow;
  for (auto _ : state) {
    // One keyframe enters, the oldest leaves; wraps around to keep the window full.
    map.insert(clouds[k], static_cast<int>(k));
    const std::size_t old = k >= kWindow ? k - kWindow : k + clouds.size() - kWindow;
    map.remove(clouds[old], static_cast<int>(old));
    k = k + 1 < clouds.size() ? k + 1 : 0;
  }
  state.SetLabel("per keyframe, 30-keyframe map");
}
BENCHMARK(BM_MapUpdateVoxelIncremental)->Unit(benchmark::kMillisecond);

/// 2000 query points from the newest keyframe, k = 5 within 1 m, as match_planes_map asks.
std::vector<Eigen::Vector3f> queries() {
  const auto& clouds = keyframes();
  std::vector<Eigen::Vector3f> q;
  for (std::size_t i = 0; i < clouds.back().size() && q.size() < 2000; i += 3) {
    q.push_back(clouds.back()[i]);
  }
  return q;
}

void BM_NearestKdTree(benchmark::State& state) {
  const auto& clouds = keyframes();
  if (clouds.size() < 2 * kWindow) return state.SkipWithError("no KITTI data");
  const FeatureIndex map = rebuild(clouds, clouds.size() - 1, 0.8);
  const std::vector<Eigen::Vector3f> q = queries();
  std::vector<int> idx;
  std::vector<float> sq;
  for (auto _ : state) {
    for (const Eigen::Vector3f& p : q) map.nearest(p, 5, idx, sq);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * q.size()));
}
BENCHMARK(BM_NearestKdTree)->Unit(benchmark::kMillisecond);

void BM_NearestVoxel(benchmark::State& state) {
  const auto& clouds = keyframes();
  if (clouds.size() < 2 * kWindow) return state.SkipWithError("no KITTI data");
  VoxelNeighbours map(0.8, 1.0);
  for (std::size_t k = clouds.size() - kWindow; k < clouds.size(); ++k) {
    map.insert(clouds[k], static_cast<int>(k));
  }
  const std::vector<Eigen::Vector3f> q = queries();
  std::vector<Eigen::Vector3f> near;
  std::vector<float> sq;
  for (auto _ : state) {
    for (const Eigen::Vector3f& p : q) map.nearest(p, 5, near, sq);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * q.size()));
}
BENCHMARK(BM_NearestVoxel)->Unit(benchmark::kMillisecond);

/// One KITTI sweep's less-flat points before thinning, in the sensor frame.
const std::vector<Eigen::Vector3f>& raw_surfaces() {
  static const std::vector<Eigen::Vector3f> cloud = [] {
    const Config config =
        load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml");
    const FrameSource source =
        FrameSource::open(std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005");
    return positions(FrontEnd(config).process(source.read(0)).features.less_flat);
  }();
  return cloud;
}

/// The map's thinning as it was: through pcl::VoxelGrid.
void BM_VoxelFilterPcl(benchmark::State& state) {
  const float leaf = static_cast<float>(state.range(0)) / 10.F;
  for (auto _ : state) benchmark::DoNotOptimize(test::pcl_voxel_grid(raw_surfaces(), leaf));
  state.counters["points"] = static_cast<double>(raw_surfaces().size());
}
BENCHMARK(BM_VoxelFilterPcl)->Arg(4)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);

/// And as it is: voxel_filter (voxel_means.h), the same voxels and means.
void BM_VoxelFilterMeans(benchmark::State& state) {
  const double leaf = static_cast<double>(state.range(0)) / 10.0;
  for (auto _ : state) benchmark::DoNotOptimize(voxel_filter(raw_surfaces(), leaf));
  state.counters["points"] = static_cast<double>(raw_surfaces().size());
}
BENCHMARK(BM_VoxelFilterMeans)->Arg(4)->Arg(8)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lidar_slam

BENCHMARK_MAIN();
