// Why read_pcd hand-reads binary and ASCII PCDs: PCL's reader against the direct bulk read on a
// real KITTI HDL-64E frame (about 123k points, 2 MB); and the .bin reader on the same points. Needs
// the unpacked data (`make data`).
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

// lidar_slam::read_kitti_bin on the same frame written as a KITTI .bin (16 bytes a point, as
// the simulator writes its sequences), into a fresh scan and into one kept from the last read
// (as `lidar_slam run` reads).
void BM_ReadKittiBin(benchmark::State& state) {
  if (frame_missing(state)) return;
  const std::string bin =
      (std::filesystem::temp_directory_path() / "lidar_slam_bench_frame.bin").string();
  lidar_slam::write_kitti_bin(bin, lidar_slam::read_pcd(kFrame).points);
  const bool kept = state.range(0) != 0;
  lidar_slam::Scan scan;
  for (auto _ : state) {
    if (kept) {
      lidar_slam::read_kitti_bin(bin, scan);
    } else {
      scan = lidar_slam::read_kitti_bin(bin);
    }
    benchmark::DoNotOptimize(scan.points.data());
  }
  std::filesystem::remove(bin);
}
BENCHMARK(BM_ReadKittiBin)->ArgName("kept")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// lidar_slam::read_pcd on the same frame written as ASCII by PCL's own writer (8 significant
// digits, as PCL tools save clouds): the ASCII path is parsed by read_pcd itself.
void BM_ReadPcdAscii(benchmark::State& state) {
  if (frame_missing(state)) return;
  const std::string ascii =
      (std::filesystem::temp_directory_path() / "lidar_slam_bench_frame_ascii.pcd").string();
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  pcl::PCDReader().read(kFrame, blob, origin, orientation, version);
  pcl::PCDWriter().writeASCII(ascii, blob, origin, orientation, 8);
  for (auto _ : state) {
    const lidar_slam::Scan scan = lidar_slam::read_pcd(ascii);
    benchmark::DoNotOptimize(scan.points.data());
  }
  std::filesystem::remove(ascii);
}
BENCHMARK(BM_ReadPcdAscii)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
