// `lidar_slam study` on the sample manifest (data_samples/study.yaml: the four simulated
// scenarios and KITTI drive 0005, every method), cut to a few frames per sequence: a study
// interrupted half-way and resumed ends with the same aggregate, byte for byte, as one run
// sequentially; Snakemake's run of the same manifest (workflow/Snakefile) writes the same
// aggregate as `study`; the Slurm profile plans every job.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "app/process_scratch.h"
#include "integration/cli_process.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = LIDAR_SLAM_SOURCE_DIR;
const std::string kBinary = LIDAR_SLAM_BINARY;
constexpr int kFrames = 6;  // frames per sequence: enough for a trajectory, cheap to run

const testing::ProcessScratch& scratch() {
  static const testing::ProcessScratch s("lidar_slam_test_study_");
  return s;
}

/// The sample manifest with absolute paths (the KITTI drive from this build's data folder)
/// and every sequence cut to its first kFrames frames.
fs::path short_manifest() {
  const fs::path out = scratch().root() / "study.yaml";
  if (fs::exists(out)) return out;
  YAML::Node m = YAML::LoadFile((kSource / "data_samples" / "study.yaml").string());
  const fs::path base = kSource / "data_samples";
  const auto absolute = [&](YAML::Node node) {
    if (!node) return;
    std::string text = node.as<std::string>();
    const std::string data = "../build/data/";
    if (text.rfind(data, 0) == 0) {
      node = (fs::path(LIDAR_SLAM_DATA_DIR) / text.substr(data.size())).string();
    } else {
      node = (base / text).lexically_normal().string();
    }
  };
  for (YAML::Node seq : m["sequences"]) {
    for (const char* key : {"input", "simulate", "config"}) absolute(seq[key]);
    if (seq["reference"]) absolute(seq["reference"]["gps"]);
    seq["frames"] = "0:" + std::to_string(kFrames);
  }
  fs::create_directories(out.parent_path());
  YAML::Emitter e;
  e << m;
  std::ofstream(out) << e.c_str() << "\n";
  return out;
}

int shell(const std::string& cmd) { return lidar_slam::testing::shell_exit_code(cmd.c_str()); }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every file under dir by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_file(e.path());
  }
  return files;
}

std::map<std::string, fs::file_time_type> finished_cells(const fs::path& out) {
  std::map<std::string, fs::file_time_type> done;
  if (!fs::is_directory(out / "cells")) return done;
  for (const auto& e : fs::recursive_directory_iterator(out / "cells")) {
    if (e.path().filename() == "cell.json") done[e.path().string()] = fs::last_write_time(e);
  }
  return done;
}

int run_study(const fs::path& out, int jobs) {
  return shell(kBinary + " study --manifest " + short_manifest().string() + " --out " +
               out.string() + " --jobs " + std::to_string(jobs) + " > " + out.string() +
               ".stdout 2>&1");
}

void expect_same_tree(const fs::path& a, const fs::path& b) {
  const auto ta = tree(a), tb = tree(b);
  ASSERT_FALSE(ta.empty()) << a;
  ASSERT_TRUE(ta.count("report.md")) << a;
  EXPECT_EQ(ta.size(), tb.size());
  for (const auto& [name, bytes] : ta) {
    ASSERT_TRUE(tb.count(name)) << name << " missing in " << b;
    EXPECT_TRUE(bytes == tb.at(name)) << name << " differs between " << a << " and " << b;
  }
}

bool have_snakemake() { return shell("snakemake --version > /dev/null 2>&1") == 0; }

std::string snakemake_config(const fs::path& out) {
  return " --config manifest=" + short_manifest().string() + " out=" + out.string() +
         " lidar_slam=" + kBinary;
}

TEST(Study, InterruptedAndResumedGivesTheAggregateOfASequentialRun) {
  ASSERT_TRUE(fs::is_directory(fs::path(LIDAR_SLAM_DATA_DIR) / "kitti_2011_09_26_drive_0005"));
  const fs::path sequential = scratch().root() / "sequential";
  ASSERT_EQ(run_study(sequential, 1), 0) << read_file(sequential.string() + ".stdout");
  const std::size_t cells = finished_cells(sequential).size();
  ASSERT_EQ(cells, 15U);  // 5 sequences x 3 methods

  const fs::path parallel = scratch().root() / "parallel";
  {
    testing::CliProcess child({"study", "--manifest", short_manifest().string(), "--out",
                               parallel.string(), "--jobs", "2"});
    ASSERT_TRUE(child.started());
    // Polled: the test waits for a state, it asserts no duration.
    for (int i = 0; i < 6000 && finished_cells(parallel).size() < 4; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    child.send(SIGINT);
    EXPECT_EQ(child.wait(120), exit_code::kInterrupted) << child.stderr_text();
    EXPECT_NE(child.stderr_text().find("INTERRUPTED"), std::string::npos);
  }
  const auto done = finished_cells(parallel);
  ASSERT_GE(done.size(), 4U);
  ASSERT_LT(done.size(), cells) << "the study finished before the signal";
  EXPECT_FALSE(fs::exists(parallel / "aggregate" / "report.md"));

  ASSERT_EQ(run_study(parallel, 2), 0) << read_file(parallel.string() + ".stdout");
  const std::string said = read_file(parallel.string() + ".stdout");
  EXPECT_NE(said.find(std::to_string(done.size()) + " done before and unchanged"),
            std::string::npos)
      << said;
  const auto after = finished_cells(parallel);
  for (const auto& [file, time] : done) EXPECT_TRUE(after.at(file) == time) << file << " redone";
  expect_same_tree(sequential / "aggregate", parallel / "aggregate");
  // An outdated simulation (another binary, say) is rendered again over its earlier folder,
  // which `simulate` replaces only with --force.
  fs::path sim_json;
  for (const auto& e : fs::directory_iterator(sequential / "sim")) {
    if (e.path().extension() == ".json") sim_json = e.path();
  }
  ASSERT_FALSE(sim_json.empty()) << "no simulation in the sample study";
  fs::remove(sim_json);
  ASSERT_EQ(run_study(sequential, 1), 0) << read_file(sequential.string() + ".stdout");
  EXPECT_TRUE(fs::exists(sim_json)) << "the simulation was not run again";
  // The cells' own results too (run.json and result.json name their folders).
  for (const auto& [file, time] : after) {
    const fs::path rel = fs::relative(fs::path(file).parent_path(), parallel);
    EXPECT_EQ(read_file(parallel / rel / "run" / "trajectory.tum"),
              read_file(sequential / rel / "run" / "trajectory.tum"))
        << rel;
  }
}

TEST(Study, SnakemakeWritesTheSameAggregateAsStudy) {
  if (!have_snakemake()) {
    GTEST_SKIP() << "snakemake is not installed (scripts/install_deps.sh installs it)";
  }
  const fs::path study = scratch().root() / "study";
  ASSERT_EQ(run_study(study, 2), 0) << read_file(study.string() + ".stdout");
  const fs::path snake = scratch().root() / "snakemake";
  fs::create_directories(snake);
  const std::string log = (scratch().root() / "snakemake.log").string();
  ASSERT_EQ(
      shell("snakemake -q -s " + (kSource / "workflow" / "Snakefile").string() + " --directory " +
            snake.string() + " --cores 2" + snakemake_config(snake) + " > " + log + " 2>&1"),
      0)
      << read_file(log);
  expect_same_tree(study / "aggregate", snake / "aggregate");
}

TEST(Study, SlurmProfileDryRunPlansEveryJob) {
  if (!have_snakemake()) {
    GTEST_SKIP() << "snakemake is not installed (scripts/install_deps.sh installs it)";
  }
  const fs::path out = scratch().root() / "dry_run";
  fs::create_directories(out);
  const std::string log = (scratch().root() / "dry_run.log").string();
  ASSERT_EQ(
      shell("snakemake -s " + (kSource / "workflow" / "Snakefile").string() + " --directory " +
            out.string() + " --profile " + (kSource / "workflow" / "profiles" / "slurm").string() +
            " --dry-run" + snakemake_config(out) + " > " + log + " 2>&1"),
      0)
      << read_file(log);
  const std::string plan = read_file(log);
  // 4 simulations, 15 cells, the aggregate and the target: every job of the study.
  for (const char* row : {"simulate +4 ", "cell +15 ", "aggregate +1 ", "total +21 "}) {
    EXPECT_TRUE(std::regex_search(plan, std::regex(std::string("\n") + row))) << row << " not in\n"
                                                                              << plan;
  }
  EXPECT_FALSE(fs::exists(out / "aggregate")) << "a dry run ran something";
}

}  // namespace
}  // namespace lidar_slam
