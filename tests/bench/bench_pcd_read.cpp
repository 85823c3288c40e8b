// Why read_pcd hand-reads binary PCDs: PCL's reader against the direct bulk read on a real
// KITTI HDL-64E frame (about 123k points, 2 MB). Needs the unpacked data (`make data`).
#include <benchmark/benchmark.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <string>

#include "lidar_slam/io/point_cloud_io.h"

namespace {

const std::string kFrame = std::string(LIDAR_SLAM_DATA_DIR) +
                           "/kitti_2011_09_26_drive_0005/velodyne_points/data/0000000000.pcd";

bool frame_missing(benchmark::State& state) {
  if (std::filesystem::exists(kFrame)) return false;
  state.SkipWithError(("missing " + kFrame + ": unpack the data first").c_str());
  return true;
}

// PCL's reader into its untyped blob: the part of the PCL path before any conversion.
void BM_PclReaderBlob(benchmark::State& state) {
  if (frame_missing(state)) return;
  for (auto _ : state) {
    pcl::PCLPointCloud2 blob;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    pcl::PCDReader().read(kFrame, blob, origin, orientation, version);
    benchmark::DoNotOptimize(blob.data.data());
  }
}
BENCHMARK(BM_PclReaderBlob)->Unit(benchmark::kMillisecond);

// PCL's reader into typed points, as a PCL user would load the frame.
void BM_PclReaderPointXYZI(benchmark::State& state) {
  if (frame_missing(state)) return;
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    pcl::PCDReader().read(kFrame, cloud);
    benchmark::DoNotOptimize(cloud.points.data());
  }
}
BENCHMARK(BM_PclReaderPointXYZI)->Unit(benchmark::kMillisecond);

// lidar_slam::read_pcd: header check, one bulk read, conversion to Points with filtering.
void BM_ReadPcdDirect(benchmark::State& state) {
  if (frame_missing(state)) return;
  for (auto _ : state) {
    const lidar_slam::Scan scan = lidar_slam::read_pcd(kFrame);
    benchmark::DoNotOptimize(scan.points.data());
  }
}
BENCHMARK(BM_ReadPcdDirect)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
