// Simulator throughput: rendering one VLP-16 sweep (28,800 rays) and writing it as .bin.
// The issue asks for at least 50 VLP-16 frames per second on one core.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "lidar_slam/io/labels.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/simulation.h"

namespace {

using lidar_slam::sim::Simulation;

std::string scenario_file(const std::string& name) {
  return std::string(LIDAR_SLAM_SOURCE_DIR) + "/data_samples/scenarios/" + name + ".yaml";
}

/// Frame rendering plus writing the .bin and .label, cycling over the first 100 frames.
void render_and_write(benchmark::State& state, const std::string& name) {
  const Simulation sim(lidar_slam::sim::load_scenario(scenario_file(name)));
  const std::string dir = (std::filesystem::temp_directory_path() / ("bench_sim_" + name)).string();
  std::filesystem::create_directories(dir);
  const int frames = std::min(100, sim.max_frames());
  int k = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const auto frame = sim.frame(k, 1);
    lidar_slam::write_kitti_bin(dir + "/frame.bin", frame.points);
    lidar_slam::write_labels(dir + "/frame.label", frame.labels);
    points += frame.points.size();
    k = (k + 1) % frames;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points_per_frame"] =
      static_cast<double>(points) / static_cast<double>(state.iterations());
  std::filesystem::remove_all(dir);
}

void BM_Demo(benchmark::State& state) { render_and_write(state, "demo"); }
void BM_CampusSlopes(benchmark::State& state) { render_and_write(state, "campus_slopes"); }
void BM_IndoorCorridor(benchmark::State& state) { render_and_write(state, "indoor_corridor"); }
void BM_OffroadAtv(benchmark::State& state) { render_and_write(state, "offroad_atv"); }

BENCHMARK(BM_Demo)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_CampusSlopes)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_IndoorCorridor)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_OffroadAtv)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
