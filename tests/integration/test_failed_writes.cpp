// Results folders on a full disk, for every command that writes one (run, compare, eval,
// ground). Whichever write fails, the command ends with a clear error (exit 2, naming the
// folder), leaves no .part file, and every file it does leave is whole: identical to the
// same file of a successful run (up to measured timings). The folder's entry point (run.json
// with "complete": true, report.md, table.md) exists only when every other file does.
//
// RLIMIT_FSIZE stands in for the full disk (cli_process.h). With the limit one byte below the
// size a file has in a successful run, writing that file (or a larger one before it) fails;
// trying the limit of every file makes each write in turn the one that fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_process.h"
#include "hostile_scene.h"
#include "lidar_slam/common/error.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::bytes;
using testing::ChildOptions;
using testing::files_under;
using testing::without_hz_column;
using testing::without_timing;

const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml";

fs::path scratch(const std::string& name) { return testing::scratch_dir("failed_writes", name); }

/// A folder for one test holding its own street input: CTest runs the tests of this file
/// as parallel processes, so nothing may be shared between them.
fs::path street_in(const fs::path& dir) { return hostile::street_sequence(dir / "street"); }

using Outcome = testing::CliOutcome;

Outcome run_cli(std::vector<std::string> args, const fs::path& out, rlim_t file_size_limit) {
  args.push_back("--out");
  args.push_back(out.string());
  ChildOptions options;
  options.file_size_limit = file_size_limit;
  return testing::run_to_end(args, 600, options);
}

/// run.json of a run that did not finish: whatever else it says, it says so.
bool is_complete_run_json(const fs::path& file) {
  const nlohmann::json j = nlohmann::json::parse(bytes(file), nullptr, false);
  return !j.is_discarded() && j.value("complete", false);
}

/// One limit per file of the successful run, each one byte below that file's size, smallest
/// first (a limit of 0 would mean no limit).
std::vector<rlim_t> limits_failing_each_file(const std::map<std::string, fs::path>& files) {
  std::set<rlim_t> limits;
  for (const auto& [name, path] : files) {
    const auto size = fs::file_size(path);
    if (size > 1) limits.insert(static_cast<rlim_t>(size - 1));
  }
  return {limits.begin(), limits.end()};
}

// `file` (left by the failed command) against `good` (the same file of the successful run).
void expect_whole(const std::string& name, const fs::path& file, const fs::path& good) {
  if (fs::path(name).filename() == "table.csv" || fs::path(name).filename() == "table.md") {
    EXPECT_EQ(without_hz_column(bytes(file)), without_hz_column(bytes(good)))
        << name << " differs from the successful run's";
    return;
  }
  if (fs::path(name).extension() != ".json") {
    EXPECT_TRUE(bytes(file) == bytes(good)) << name << " differs from the successful run's";
    return;
  }
  const nlohmann::json left = nlohmann::json::parse(bytes(file), nullptr, false);
  ASSERT_FALSE(left.is_discarded()) << name << " is half-written";
  const fs::path file_name = fs::path(name).filename();
  const bool says_incomplete = left.is_object() && !left.value("complete", false);
  if ((file_name == "run.json" || file_name == "compare.json") && says_incomplete) return;
  EXPECT_EQ(without_timing(left), without_timing(nlohmann::json::parse(bytes(good)))) << name;
}

/// Runs `args` once without a limit, then once with each limit of limits_failing_each_file,
/// into the same folder name (files that name the folder, e.g. report.md, then compare byte
/// for byte), and checks what every failed run leaves. `entry` is the folder's entry point.
void expect_no_half_written_results(const fs::path& dir, const std::vector<std::string>& args,
                                    const std::string& entry) {
  const fs::path out = dir / "out";
  const Outcome ok = run_cli(args, out, 0);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const fs::path good_dir = dir / "good";
  fs::rename(out, good_dir);
  const auto good = files_under(good_dir);
  ASSERT_TRUE(good.count(entry)) << entry << " missing from the successful run";

  const std::vector<rlim_t> limits = limits_failing_each_file(good);
  ASSERT_GE(limits.size(), 3U);
  for (const rlim_t limit : limits) {
    SCOPED_TRACE("file size limit " + std::to_string(limit) + " bytes");
    fs::remove_all(out);
    const Outcome failed = run_cli(args, out, limit);
    EXPECT_EQ(failed.code, exit_code::kBadInput) << failed.err;
    EXPECT_NE(failed.err.find("lidar_slam: error"), std::string::npos) << failed.err;
    EXPECT_NE(failed.err.find(out.string()), std::string::npos) << failed.err;

    const auto left = files_under(out);
    for (const auto& [name, path] : left) {
      EXPECT_NE(fs::path(name).extension(), ".part") << name << " left behind";
      const auto same = good.find(name);
      if (same == good.end()) {
        ADD_FAILURE() << name << " is not a file of the successful run";
        continue;
      }
      expect_whole(name, path, same->second);
    }
    const bool entry_present = left.count(entry) > 0 && (fs::path(entry).filename() != "run.json" ||
                                                         is_complete_run_json(out / entry));
    EXPECT_FALSE(entry_present) << entry << " presents the folder as complete, yet a write failed";
  }
}

TEST(FullDisk, RunLeavesOnlyWholeFilesAndRunJsonSaysIncomplete) {
  const fs::path dir = scratch("run");
  const fs::path input = street_in(dir);
  expect_no_half_written_results(
      dir, {"run", "--config", kConfig, "--input", input.string(), "--quiet", "--save-map"},
      "run.json");
}

TEST(FullDisk, CompareLeavesOnlyWholeFilesAndNoReport) {
  const fs::path dir = scratch("compare");
  const fs::path input = street_in(dir);
  expect_no_half_written_results(
      dir,
      {"compare", "--config", kConfig, "--input", input.string(), "--gt-poses",
       (input / "poses.tum").string(), "--methods", "lego", "--quiet"},
      "report.md");
}

TEST(FullDisk, EvalLeavesOnlyWholeFilesAndNoReport) {
  const fs::path dir = scratch("eval");
  const std::string poses = (street_in(dir) / "poses.tum").string();
  expect_no_half_written_results(
      dir, {"eval", "--config", kConfig, "--trajectory", poses, "--gt-poses", poses}, "report.md");
}

TEST(FullDisk, GroundLeavesOnlyWholeFilesAndNoTable) {
  const fs::path dir = scratch("ground");
  const fs::path input = street_in(dir);
  expect_no_half_written_results(dir,
                                 {"ground", "--config", kConfig, "--input", input.string(),
                                  "--methods", "lego,refined,gpf", "--quiet"},
                                 "table.md");
}

/// Folders beside `out` whose name starts with out's: the staging (OUT.new-PID) and set-aside
/// (OUT.old-PID) folders of StagedFolder, which must not outlive a command.
std::vector<std::string> siblings_left(const fs::path& out) {
  std::vector<std::string> left;
  const std::string prefix = out.filename().string() + ".";
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0) left.push_back(name);
  }
  return left;
}

// --force into a finished folder, then the disk fills: the earlier result stays as it was,
// byte for byte, and neither the failed rerun's files nor its staging folder are left.
TEST(FullDisk, ForcedRerunThatFailsKeepsTheEarlierResultWhole) {
  const fs::path dir = scratch("force");
  const fs::path out = dir / "out";
  const std::vector<std::string> args = {
      "run", "--config", kConfig, "--input", street_in(dir).string(), "--quiet", "--force"};
  ASSERT_EQ(run_cli(args, out, 0).code, 0);
  ASSERT_TRUE(is_complete_run_json(out / "run.json"));
  const auto before = files_under(out);
  std::map<std::string, std::string> before_bytes;
  for (const auto& [name, path] : before) before_bytes[name] = bytes(path);
  const auto trajectory_size = fs::file_size(out / "trajectory.tum");

  const Outcome failed = run_cli(args, out, static_cast<rlim_t>(trajectory_size - 1));
  EXPECT_EQ(failed.code, exit_code::kBadInput) << failed.err;
  const auto after = files_under(out);
  EXPECT_EQ(after.size(), before.size());
  for (const auto& [name, path] : after) {
    EXPECT_TRUE(before_bytes.count(name) && before_bytes[name] == bytes(path))
        << name << " changed by the failed rerun";
  }
  EXPECT_TRUE(siblings_left(out).empty()) << siblings_left(out).front() << " left behind";
}

// Without --force every command refuses a non-empty results folder (exit 2, naming it) and
// leaves it untouched; with --force it replaces only an earlier result of the same command
// (a folder holding that command's marker file), never some other folder.
void expect_refused(const std::vector<std::string>& args, const fs::path& out) {
  const Outcome refused = run_cli(args, out, 0);
  EXPECT_EQ(refused.code, exit_code::kBadInput) << refused.err;
  EXPECT_NE(refused.err.find(out.string()), std::string::npos) << refused.err;
  EXPECT_EQ(bytes(out / "precious.txt"), "keep me\n");
  EXPECT_TRUE(siblings_left(out).empty()) << siblings_left(out).front() << " left behind";
}

void expect_replaced_only_with_force(const std::string& name, std::vector<std::string> args,
                                     const std::string& marker) {
  SCOPED_TRACE(name);
  const fs::path dir = scratch("force_" + name);
  const fs::path out = dir / "out";
  const fs::path input = street_in(dir);
  for (std::string& a : args) {
    if (a == "INPUT") a = input.string();
    if (a == "POSES") a = (input / "poses.tum").string();
  }
  fs::create_directories(out);
  std::ofstream(out / "precious.txt") << "keep me\n";
  expect_refused(args, out);
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  expect_refused(forced, out);  // not an earlier result: no marker file
  std::ofstream(out / marker) << "{}";
  const Outcome replaced = run_cli(forced, out, 0);
  ASSERT_EQ(replaced.code, 0) << replaced.err;
  EXPECT_FALSE(fs::exists(out / "precious.txt")) << "the earlier folder was not replaced";
  EXPECT_NE(bytes(out / marker), "{}") << marker << " is the earlier one";
  EXPECT_TRUE(siblings_left(out).empty()) << siblings_left(out).front() << " left behind";
}

TEST(ForceRule, EveryCommandRefusesANonEmptyFolderAndReplacesOnlyItsOwnResult) {
  const std::string scenario =
      std::string(LIDAR_SLAM_SOURCE_DIR) + "/data_samples/scenarios/demo.yaml";
  expect_replaced_only_with_force(
      "run", {"run", "--config", kConfig, "--input", "INPUT", "--quiet", "--frames", "0:3"},
      "run.json");
  expect_replaced_only_with_force("compare",
                                  {"compare", "--config", kConfig, "--input", "INPUT", "--gt-poses",
                                   "POSES", "--methods", "lego", "--quiet", "--frames", "0:5"},
                                  "compare.json");
  expect_replaced_only_with_force(
      "eval", {"eval", "--config", kConfig, "--trajectory", "POSES", "--gt-poses", "POSES"},
      "result.json");
  expect_replaced_only_with_force("ground",
                                  {"ground", "--config", kConfig, "--input", "INPUT", "--methods",
                                   "lego", "--frames", "0:2", "--quiet"},
                                  "table.json");
  expect_replaced_only_with_force("simulate", {"simulate", "--scenario", scenario, "--frames", "2"},
                                  "scenario.yaml");
}

// `simulate` writes beside OUT and swaps the folder in at the end; a failed write must leave
// no staging folder, and an earlier finished sequence in OUT must survive untouched.
TEST(FullDisk, SimulateLeavesNoPartialFolderAndKeepsTheEarlierSequence) {
  const fs::path dir = scratch("simulate");
  const fs::path out = dir / "seq";
  const std::vector<std::string> args = {
      "simulate",
      "--scenario",
      std::string(LIDAR_SLAM_SOURCE_DIR) + "/data_samples/scenarios/demo.yaml",
      "--frames",
      "2",
      "--force"};
  const Outcome fresh = run_cli(args, out, 100000);  // a frame file is about 300 kB
  EXPECT_EQ(fresh.code, exit_code::kBadInput) << fresh.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(siblings_left(out).empty()) << siblings_left(out).front() << " left behind";

  ASSERT_EQ(run_cli(args, out, 0).code, 0);
  const std::string poses = bytes(out / "poses.tum");
  const Outcome failed = run_cli(args, out, 100000);
  EXPECT_EQ(failed.code, exit_code::kBadInput) << failed.err;
  EXPECT_TRUE(siblings_left(out).empty()) << siblings_left(out).front() << " left behind";
  EXPECT_EQ(bytes(out / "poses.tum"), poses) << "the earlier sequence was damaged";
  EXPECT_TRUE(fs::exists(out / "scenario.yaml"));
}

}  // namespace
}  // namespace lidar_slam
