// Front-end speed on real KITTI HDL-64E scans (shared/data, unpacked into LIDAR_SLAM_DATA_DIR)
// and on a ray-cast VLP-16 sweep. One core; figures are per scan.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../frontend/synthetic_scene.h"
#include "lidar_slam/common/voxel_means.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/feature_extraction.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/segmentation.h"
#include "lidar_slam/io/point_cloud_io.h"

namespace lidar_slam {
namespace {

constexpr std::size_t kFrames = 10;  // every 15th frame of the drive

const Config& kitti_config() {
  static const Config config =
      load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml");
  return config;
}

const std::vector<Scan>& kitti_scans() {
  static const std::vector<Scan> scans = [] {
    const std::filesystem::path dir = std::filesystem::path(LIDAR_SLAM_DATA_DIR) /
                                      "kitti_2011_09_26_drive_0005/velodyne_points/data";
    std::vector<std::string> paths;
    if (std::filesystem::is_directory(dir)) {
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".pcd") paths.push_back(entry.path().string());
      }
    }
    std::sort(paths.begin(), paths.end());
    std::vector<Scan> out;
    for (std::size_t i = 0; i < paths.size() && out.size() < kFrames; i += 15) {
      out.push_back(read_pcd(paths[i]));
    }
    return out;
  }();
  return scans;
}

const std::vector<RangeImage>& kitti_images() {
  static const std::vector<RangeImage> images = [] {
    std::vector<RangeImage> out;
    for (const Scan& scan : kitti_scans()) out.push_back(project_scan(scan, kitti_config().sensor));
    return out;
  }();
  return images;
}

bool have_data(benchmark::State& state) {
  if (!kitti_scans().empty()) return true;
  state.SkipWithError("real data not unpacked (run: cmake --build <build> --target data)");
  return false;
}

void BM_Projection_HDL64(benchmark::State& state) {
  if (!have_data(state)) return;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        project_scan(kitti_scans()[i++ % kitti_scans().size()], kitti_config().sensor));
  }
}
BENCHMARK(BM_Projection_HDL64)->Unit(benchmark::kMillisecond);

void BM_Ground_HDL64(benchmark::State& state, const std::string& method) {
  if (!have_data(state)) return;
  const auto extractor =
      make_ground_extractor(method, kitti_config().ground, kitti_config().sensor);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(extractor->extract(kitti_images()[i++ % kitti_images().size()]));
  }
}
BENCHMARK_CAPTURE(BM_Ground_HDL64, lego, std::string("lego"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ground_HDL64, refined, std::string("refined"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ground_HDL64, gpf, std::string("gpf"))->Unit(benchmark::kMillisecond);

void BM_Segmentation_HDL64(benchmark::State& state) {
  if (!have_data(state)) return;
  const auto extractor =
      make_ground_extractor("refined", kitti_config().ground, kitti_config().sensor);
  std::vector<GroundLabels> ground;
  for (const RangeImage& image : kitti_images()) ground.push_back(extractor->extract(image));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kitti_images().size();
    benchmark::DoNotOptimize(segment_image(kitti_images()[k], ground[k],
                                           kitti_config().segmentation,
                                           kitti_config().ground.lego.ground_scan_index));
  }
}
BENCHMARK(BM_Segmentation_HDL64)->Unit(benchmark::kMillisecond);

void BM_Features_HDL64(benchmark::State& state) {
  if (!have_data(state)) return;
  const auto extractor =
      make_ground_extractor("refined", kitti_config().ground, kitti_config().sensor);
  std::vector<SegmentedCloud> clouds;
  for (const RangeImage& image : kitti_images()) {
    clouds.push_back(segment_image(image, extractor->extract(image), kitti_config().segmentation,
                                   kitti_config().ground.lego.ground_scan_index));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kitti_images().size();
    benchmark::DoNotOptimize(extract_features(kitti_images()[k], clouds[k], kitti_config().features,
                                              kitti_config().sensor.scan_period));
  }
}
BENCHMARK(BM_Features_HDL64)->Unit(benchmark::kMillisecond);

/// The less-flat downsampling alone: the voxel grouping of feature extraction on one sweep's
/// less-flat candidates before filtering (all entries of the segmented cloud, row by row).
void BM_VoxelFilter_HDL64(benchmark::State& state) {
  if (!have_data(state)) return;
  const RangeImage& image = kitti_images().front();
  const auto extractor =
      make_ground_extractor("refined", kitti_config().ground, kitti_config().sensor);
  const SegmentedCloud cloud =
      segment_image(image, extractor->extract(image), kitti_config().segmentation,
                    kitti_config().ground.lego.ground_scan_index);
  std::vector<std::vector<Eigen::Vector3f>> rows(static_cast<std::size_t>(image.rows));
  for (const SegmentedPoint& s : cloud.points) {
    rows[static_cast<std::size_t>(s.cell / image.cols)].push_back(
        image.point[static_cast<std::size_t>(s.cell)]);
  }
  VoxelGrouping<double> grouping;
  for (auto _ : state) {
    std::size_t voxels = 0;
    for (const std::vector<Eigen::Vector3f>& row : rows) {
      grouping.group(row.size(), 0.2,
                     [&](std::size_t i) -> const Eigen::Vector3f& { return row[i]; });
      voxels += grouping.voxels().size();
    }
    benchmark::DoNotOptimize(voxels);
  }
  state.counters["points"] = static_cast<double>(cloud.points.size());
}
BENCHMARK(BM_VoxelFilter_HDL64)->Unit(benchmark::kMillisecond);

void BM_FrontEnd_HDL64(benchmark::State& state, const std::string& method) {
  if (!have_data(state)) return;
  const FrontEnd front_end(kitti_config(), method);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(front_end.process(kitti_scans()[i++ % kitti_scans().size()]));
  }
}
BENCHMARK_CAPTURE(BM_FrontEnd_HDL64, lego, std::string("lego"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEnd_HDL64, refined, std::string("refined"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEnd_HDL64, gpf, std::string("gpf"))->Unit(benchmark::kMillisecond);

void BM_FrontEndReused_HDL64(benchmark::State& state, const std::string& method) {
  if (!have_data(state)) return;
  const FrontEnd front_end(kitti_config(), method);
  FrontEndResult result;
  std::size_t i = 0;
  for (auto _ : state) {
    front_end.process(kitti_scans()[i++ % kitti_scans().size()], result);
    benchmark::DoNotOptimize(result.features.less_flat.data());
  }
}
BENCHMARK_CAPTURE(BM_FrontEndReused_HDL64, lego, std::string("lego"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEndReused_HDL64, refined, std::string("refined"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEndReused_HDL64, gpf, std::string("gpf"))->Unit(benchmark::kMillisecond);

/// A VLP-16 in a 20 x 12 m room with a few boxes, ray-cast in memory.
struct Vlp16Room {
  Config config;
  Scan scan;
  Vlp16Room() {
    config.sensor = test::vlp16();
    config.sensor.mount.z = 0.7;
    config.ground.gpf.sensor_height = 0.7;
    scan = test::simulate(config.sensor, test::room_scene()).scan;
  }
};

const Vlp16Room& vlp16_room() {
  static const Vlp16Room room;
  return room;
}

/// A fresh result per scan (FrontEnd::process(scan)): every buffer allocated again.
void BM_FrontEnd_VLP16(benchmark::State& state, const std::string& method) {
  const Vlp16Room& room = vlp16_room();
  const FrontEnd front_end(room.config, method);
  for (auto _ : state) benchmark::DoNotOptimize(front_end.process(room.scan));
  state.counters["points"] = static_cast<double>(room.scan.points.size());
}
BENCHMARK_CAPTURE(BM_FrontEnd_VLP16, lego, std::string("lego"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEnd_VLP16, refined, std::string("refined"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEnd_VLP16, gpf, std::string("gpf"))->Unit(benchmark::kMillisecond);

/// One result reused for every scan (FrontEnd::process(scan, result)), as a sequence runs.
void BM_FrontEndReused_VLP16(benchmark::State& state, const std::string& method) {
  const Vlp16Room& room = vlp16_room();
  const FrontEnd front_end(room.config, method);
  FrontEndResult result;
  for (auto _ : state) {
    front_end.process(room.scan, result);
    benchmark::DoNotOptimize(result.features.less_flat.data());
  }
}
BENCHMARK_CAPTURE(BM_FrontEndReused_VLP16, lego, std::string("lego"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEndReused_VLP16, refined, std::string("refined"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FrontEndReused_VLP16, gpf, std::string("gpf"))->Unit(benchmark::kMillisecond);

/// The VLP-16 stages one by one (refined ground), to see where the full front end spends;
/// outputs reused between iterations, as in BM_FrontEndReused_VLP16.
void BM_Projection_VLP16(benchmark::State& state) {
  const Vlp16Room& room = vlp16_room();
  RangeImage image;
  ProjectionScratch scratch;
  for (auto _ : state) {
    project_scan(room.scan, room.config.sensor, image, scratch);
    benchmark::DoNotOptimize(image.range.data());
  }
}
BENCHMARK(BM_Projection_VLP16)->Unit(benchmark::kMillisecond);

void BM_Ground_VLP16(benchmark::State& state, const std::string& method) {
  const Vlp16Room& room = vlp16_room();
  const RangeImage image = project_scan(room.scan, room.config.sensor);
  const auto extractor = make_ground_extractor(method, room.config.ground, room.config.sensor);
  for (auto _ : state) benchmark::DoNotOptimize(extractor->extract(image));
}
BENCHMARK_CAPTURE(BM_Ground_VLP16, lego, std::string("lego"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ground_VLP16, refined, std::string("refined"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ground_VLP16, gpf, std::string("gpf"))->Unit(benchmark::kMillisecond);

void BM_Segmentation_VLP16(benchmark::State& state) {
  const Vlp16Room& room = vlp16_room();
  const RangeImage image = project_scan(room.scan, room.config.sensor);
  const GroundLabels ground =
      make_ground_extractor("refined", room.config.ground, room.config.sensor)->extract(image);
  SegmentedCloud cloud;
  std::vector<int> queue;
  for (auto _ : state) {
    segment_image(image, ground, room.config.segmentation,
                  room.config.ground.lego.ground_scan_index, cloud, queue);
    benchmark::DoNotOptimize(cloud.points.data());
  }
}
BENCHMARK(BM_Segmentation_VLP16)->Unit(benchmark::kMillisecond);

void BM_Features_VLP16(benchmark::State& state) {
  const Vlp16Room& room = vlp16_room();
  const RangeImage image = project_scan(room.scan, room.config.sensor);
  const SegmentedCloud cloud = segment_image(
      image,
      make_ground_extractor("refined", room.config.ground, room.config.sensor)->extract(image),
      room.config.segmentation, room.config.ground.lego.ground_scan_index);
  Features features;
  FeatureBuffers buffers;
  for (auto _ : state) {
    extract_features(image, cloud, room.config.features, room.config.sensor.scan_period, features,
                     buffers);
    benchmark::DoNotOptimize(features.less_flat.data());
  }
}
BENCHMARK(BM_Features_VLP16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lidar_slam

BENCHMARK_MAIN();
