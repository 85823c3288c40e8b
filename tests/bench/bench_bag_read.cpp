// What reading frames from a ROS 2 bag of PointCloud2 (.db3, and .mcap with plain, zstd and
// lz4 chunks) costs against reading the same KITTI drive 0005 scans as binary PCD files: the
// first 10 frames through FrameSource, the bags written by tests/fixtures/write_ros2_bag.py
// (and @mcap/core through write_mcap.js) into the build tree on first use. Needs the unpacked
// data (`make data`), python3 and the npm packages of scripts/install_deps.sh.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "lidar_slam/io/frame_source.h"

namespace {

constexpr std::size_t kFrames = 10;
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
const std::string kBag = std::string(LIDAR_SLAM_DATA_DIR) + "/../bench_kitti_10.db3";
const std::string kFixtures = std::string(LIDAR_SLAM_SOURCE_DIR) + "/tests/fixtures";
const char* const kCompressions[] = {"none", "zstd", "lz4"};

std::string mcap_of(const std::string& compression) {
  return std::string(LIDAR_SLAM_DATA_DIR) + "/../bench_kitti_10_" + compression + ".mcap";
}

// The MCAP file of `compression` (state.range(0) indexes kCompressions), written on first use.
bool mcap_missing(benchmark::State& state, std::string& path) {
  const std::string compression = kCompressions[state.range(0)];
  path = mcap_of(compression);
  state.SetLabel(compression);
  if (std::filesystem::exists(path)) return false;
  const std::string write = "python3 " + kFixtures + "/write_ros2_bag.py kitti " + kDrive + " " +
                            std::to_string(kFrames) + " - | node " + kFixtures + "/write_mcap.js " +
                            path + " " + compression + " 1048576";
  if (std::system(write.c_str()) == 0) return false;
  std::filesystem::remove(path);
  state.SkipWithError(("could not write " + path + " (data unpacked? npm packages?)").c_str());
  return true;
}

bool bag_missing(benchmark::State& state) {
  if (!std::filesystem::exists(kBag)) {
    const std::string write = "python3 " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                              "/tests/fixtures/write_ros2_bag.py kitti " + kDrive + " " +
                              std::to_string(kFrames) + " " + kBag;
    if (std::system(write.c_str()) != 0) {
      state.SkipWithError(("could not write " + kBag + " (unpack the data first)").c_str());
      return true;
    }
  }
  return false;
}

void read_frames(benchmark::State& state, const lidar_slam::FrameSource& source) {
  lidar_slam::Scan scan;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kFrames; ++i) {
      source.read(i, scan);
      benchmark::DoNotOptimize(scan.points.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kFrames));
}

void BM_ReadPcdFrames(benchmark::State& state) {
  if (bag_missing(state)) return;
  read_frames(state, lidar_slam::FrameSource::open(kDrive));
}
BENCHMARK(BM_ReadPcdFrames)->Unit(benchmark::kMillisecond);

void BM_ReadBagFrames(benchmark::State& state) {
  if (bag_missing(state)) return;
  read_frames(state, lidar_slam::FrameSource::open(kBag));
}
BENCHMARK(BM_ReadBagFrames)->Unit(benchmark::kMillisecond);

// Opening the bag: the index pass over the 10 headers.
void BM_OpenBag(benchmark::State& state) {
  if (bag_missing(state)) return;
  for (auto _ : state) benchmark::DoNotOptimize(lidar_slam::FrameSource::open(kBag).size());
}
BENCHMARK(BM_OpenBag)->Unit(benchmark::kMillisecond);

void BM_ReadMcapFrames(benchmark::State& state) {
  std::string path;
  if (mcap_missing(state, path)) return;
  read_frames(state, lidar_slam::FrameSource::open(path));
}
BENCHMARK(BM_ReadMcapFrames)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// Opening the MCAP file: the summary, the message indexes and the 10 headers.
void BM_OpenMcap(benchmark::State& state) {
  std::string path;
  if (mcap_missing(state, path)) return;
  for (auto _ : state) benchmark::DoNotOptimize(lidar_slam::FrameSource::open(path).size());
}
BENCHMARK(BM_OpenMcap)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
