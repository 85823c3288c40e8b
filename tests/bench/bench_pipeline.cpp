// Whole-pipeline throughput on the real KITTI drive (read + front end + odometry + mapping),
// and the back end alone on pre-computed features. items_per_second = frames per second.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "lidar_slam/backend/pipeline.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/io/frame_source.h"

namespace lidar_slam {
namespace {

const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml";

std::size_t frames_to_use(const FrameSource& source) {
  return std::min<std::size_t>(source.size(), 60);
}

void BM_WholePipelineHdl64(benchmark::State& state) {
  const Config config = load_config(kConfig);
  const FrameSource source = FrameSource::open(kDrive);
  const std::size_t n = frames_to_use(source);
  for (auto _ : state) {
    const FrontEnd front_end(config);
    SlamPipeline pipeline(config);
    for (std::size_t i = 0; i < n; ++i) {
      benchmark::DoNotOptimize(pipeline.process(front_end.process(source.read(i)).features));
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_WholePipelineHdl64)->Unit(benchmark::kMillisecond)->Iterations(1);

std::vector<Features> precomputed(const Config& config, std::size_t& n) {
  const FrameSource source = FrameSource::open(kDrive);
  n = frames_to_use(source);
  const FrontEnd front_end(config);
  std::vector<Features> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(front_end.process(source.read(i)).features);
  return out;
}

void BM_BackEndHdl64(benchmark::State& state) {
  Config config = load_config(kConfig);
  config.mapping.enabled = state.range(0) != 0;
  std::size_t n = 0;
  const std::vector<Features> features = precomputed(config, n);
  for (auto _ : state) {
    SlamPipeline pipeline(config);
    for (const Features& f : features) benchmark::DoNotOptimize(pipeline.process(f));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.SetLabel(config.mapping.enabled ? "odometry + mapping" : "odometry only");
}
BENCHMARK(BM_BackEndHdl64)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_FrontEndHdl64(benchmark::State& state) {
  const Config config = load_config(kConfig);
  const FrameSource source = FrameSource::open(kDrive);
  const std::size_t n = frames_to_use(source);
  std::vector<Scan> scans;
  for (std::size_t i = 0; i < n; ++i) scans.push_back(source.read(i));
  const FrontEnd front_end(config);
  for (auto _ : state) {
    for (const Scan& s : scans) benchmark::DoNotOptimize(front_end.process(s));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_FrontEndHdl64)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ReadHdl64(benchmark::State& state) {
  const FrameSource source = FrameSource::open(kDrive);
  const std::size_t n = frames_to_use(source);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) benchmark::DoNotOptimize(source.read(i));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_ReadHdl64)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace lidar_slam

BENCHMARK_MAIN();
