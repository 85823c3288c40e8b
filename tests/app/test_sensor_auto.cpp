// The sensor model found in the data and the loud end of a run that could not track, end to
// end through the CLI: a simulated 20 Hz HDL-32E read with configs/hdl32e.yaml as shipped,
// and sequences of noise or of returns beyond the range limits.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "integration/cli_process.h"
#include "process_scratch.h"

namespace {

namespace fs = std::filesystem;

const lidar_slam::testing::ProcessScratch process_scratch("lidar_slam_test_sensor_auto_");
const fs::path& work_dir() { return process_scratch.root(); }

struct Outcome {
  int code = -1;
  std::string stderr_text;
};

/// Runs the CLI with `args`, keeping its stderr.
Outcome cli(const std::string& args) {
  fs::create_directories(work_dir());
  const fs::path err = work_dir() / "stderr.txt";
  const std::string cmd =
      std::string(LIDAR_SLAM_BINARY) + " " + args + " > /dev/null 2> " + err.string();
  Outcome out;
  out.code = lidar_slam::testing::shell_exit_code(cmd.c_str());
  std::ifstream in(err);
  out.stderr_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return out;
}

nlohmann::json run_json(const fs::path& out) {
  std::ifstream in(out / "run.json");
  return nlohmann::json::parse(in);
}

std::string config(const std::string& name) {
  return std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/" + name + ".yaml";
}

/// The demo street seen by an HDL-32E turning at 20 Hz (1084 firings a turn), as `format`
/// (pcd carries the ring field, bin does not).
fs::path simulate_hdl32e_20hz(const std::string& format) {
  const fs::path out = work_dir() / ("hdl32e_20hz_" + format);
  if (fs::exists(out / "poses.tum")) return out;
  std::ifstream in(std::string(LIDAR_SLAM_SOURCE_DIR) + "/data_samples/scenarios/demo.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string model = "  model: vlp16\n";
  const std::size_t at = text.find(model);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, model.size(), "  model: hdl32e\n  rate: 20.0\n  columns: 1084\n");
  fs::create_directories(work_dir());
  const fs::path yaml = work_dir() / "hdl32e_20hz.yaml";
  std::ofstream(yaml) << text;
  EXPECT_EQ(cli("simulate --scenario " + yaml.string() + " --frames 30 --format " + format +
                " --out " + out.string())
                .code,
            0);
  return out;
}

/// `frames` KITTI .bin scans of `points` returns drawn by `draw` (x, y, z).
template <class Draw>
fs::path write_bins(const std::string& name, int frames, int points, Draw draw) {
  const fs::path dir = work_dir() / name;
  fs::create_directories(dir);
  std::mt19937 rng(7);
  for (int k = 0; k < frames; ++k) {
    char file[32];
    std::snprintf(file, sizeof file, "%010d.bin", k);
    std::ofstream out(dir / file, std::ios::binary);
    for (int i = 0; i < points; ++i) {
      const std::vector<float> p = draw(rng);
      const float xyzi[4] = {p[0], p[1], p[2], 0.F};
      out.write(reinterpret_cast<const char*>(xyzi), sizeof xyzi);
    }
  }
  return dir;
}

TEST(SensorAuto, Hdl32eAt20HzWithTheShippedConfigSkipsNoFrame) {
  for (const std::string format : {"pcd", "bin"}) {
    const fs::path seq = simulate_hdl32e_20hz(format);
    const fs::path out = work_dir() / ("run_" + format);
    const Outcome o = cli("run --quiet --config " + config("hdl32e") + " --input " + seq.string() +
                          " --out " + out.string() + " --strict");
    ASSERT_EQ(o.code, 0) << o.stderr_text;
    const nlohmann::json run = run_json(out);
    EXPECT_EQ(run["skipped_frames"], 0) << format;
    EXPECT_EQ(run["status"], "ok") << format;
    EXPECT_EQ(run["sensor"]["columns"], 1084) << format;
    EXPECT_EQ(run["sensor"]["rows"], 32) << format;
    EXPECT_EQ(run["sensor"]["rows_source"],
              format == "pcd" ? "data, ring" : "data, elevation clusters");
    EXPECT_NEAR(run["sensor"]["elevations_deg"][0].get<double>(), -30.67, 1e-3);
    EXPECT_NEAR(run["sensor"]["elevations_deg"][31].get<double>(), 10.67, 1e-3);
    EXPECT_NE(o.stderr_text.find("1084 columns (data"), std::string::npos) << o.stderr_text;
  }
}

TEST(SensorAuto, ExplicitColumnsThatStripeTheImageWarnAndDegrade) {
  const fs::path seq = simulate_hdl32e_20hz("pcd");
  const fs::path cfg = work_dir() / "hdl32e_1800.yaml";
  std::ofstream(cfg) << "sensor:\n  rows: 32\n  columns: 1800\n  elevation_bottom_deg: -30.67\n"
                        "  elevation_resolution_deg: 1.3333\n";
  const fs::path out = work_dir() / "run_1800";
  const Outcome o = cli("run --quiet --config " + cfg.string() + " --input " + seq.string() +
                        " --out " + out.string() + " --strict");
  EXPECT_EQ(o.code, 4) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find("use columns: 1084"), std::string::npos) << o.stderr_text;
  const nlohmann::json run = run_json(out);
  EXPECT_EQ(run["status"], "degraded");
  EXPECT_GT(run["causes"]["odometry_few_features"].get<int>(), 15);
  ASSERT_EQ(run["sensor"]["warnings"].size(), 1U);
}

TEST(SensorAuto, NoiseScansEndDegradedWithTheirCauses) {
  const fs::path seq = write_bins("noise", 20, 20000, [](std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-30.F, 30.F);
    return std::vector<float>{u(rng), u(rng), 0.1F * u(rng)};
  });
  const fs::path out = work_dir() / "run_noise";
  const std::string args = "run --quiet --config " + config("vlp16") + " --input " + seq.string() +
                           " --out " + out.string() + " --force";
  const Outcome relaxed = cli(args);
  EXPECT_EQ(relaxed.code, 0) << relaxed.stderr_text;
  EXPECT_NE(relaxed.stderr_text.find("warning: "), std::string::npos) << relaxed.stderr_text;
  const Outcome strict = cli(args + " --strict");
  EXPECT_EQ(strict.code, 4) << strict.stderr_text;
  const nlohmann::json run = run_json(out);
  EXPECT_EQ(run["status"], "degraded");
  EXPECT_GT(run["degraded_frames"].get<int>() + run["odometry_failed_frames"].get<int>(), 1);
}

TEST(SensorAuto, ReturnsBeyondTheRangeEndDegradedOrCannotFindTheSensor) {
  const fs::path seq = write_bins("far", 10, 5000, [](std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.F, 1.F);
    return std::vector<float>{300.F + u(rng), 300.F * u(rng), 10.F * u(rng)};
  });
  const fs::path out = work_dir() / "run_far";
  const Outcome o = cli("run --quiet --config " + config("vlp16") + " --input " + seq.string() +
                        " --out " + out.string() + " --strict");
  EXPECT_EQ(o.code, 4) << o.stderr_text;
  const nlohmann::json run = run_json(out);
  EXPECT_EQ(run["status"], "degraded");
  EXPECT_EQ(run["causes"]["unregistered"], 9);  // every frame after the first
  EXPECT_EQ(run["lost"]["frame"], 3);           // the map matched none of frames 1-3
  // With `auto` there is nothing to find the sensor from: an input error naming the file.
  const Outcome a = cli("run --quiet --config " + config("hdl32e") + " --input " + seq.string() +
                        " --out " + (work_dir() / "run_far_auto").string());
  EXPECT_EQ(a.code, 2) << a.stderr_text;
  EXPECT_NE(a.stderr_text.find("0000000000.bin"), std::string::npos) << a.stderr_text;
  EXPECT_NE(a.stderr_text.find("is auto"), std::string::npos) << a.stderr_text;
}

}  // namespace
