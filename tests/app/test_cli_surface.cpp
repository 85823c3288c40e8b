// Issue 23: the CLI as a user of evo or KISS-ICP meets it. Results go to stdout, progress and
// diagnostics to stderr; a log (not a terminal) holds no carriage-return redraws; --json
// prints the result object; the recorded command, pasted into a shell, runs again to the same
// bytes; a mistyped word is named with the nearest valid one; help shows the real defaults.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "integration/cli_process.h"
#include "lidar_slam/common/nearest_word.h"
#include "lidar_slam/common/shell_quote.h"
#include "lidar_slam/config/eval_options.h"
#include "process_scratch.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml";
const std::string kBinary = LIDAR_SLAM_BINARY;

const testing::ProcessScratch process_scratch("lidar_slam_test_cli_surface_");

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Streams {
  int code = -1;
  std::string out, err;
};

/// Runs a shell command line with stdout and stderr into files of their own (so neither is
/// a terminal) and CI unset, as a user's `cmd > out.log 2> err.log` would.
Streams run_shell(const std::string& command) {
  const fs::path dir = process_scratch.root();
  fs::create_directories(dir);
  const std::string cmd = "env -u CI -u LIDAR_SLAM_PROGRESS " + command + " > " +
                          (dir / "stdout").string() + " 2> " + (dir / "stderr").string();
  return {lidar_slam::testing::shell_exit_code(cmd.c_str()), slurp(dir / "stdout"),
          slurp(dir / "stderr")};
}

std::string run_words(const fs::path& out) {
  return shell_command({kBinary, "run", "--config", kConfig, "--input", kDrive, "--frames", "0:3",
                        "--out", out.string()});
}

TEST(CliStreams, RunPrintsItsSummaryOnStdoutAndAPlainProgressLogOnStderr) {
  const Streams s = run_shell(run_words(process_scratch.root() / "plain"));
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(s.out.rfind("lidar_slam run: 3 frames in ", 0), 0U) << s.out;
  EXPECT_EQ(s.err.find("lidar_slam run:"), std::string::npos) << s.err;
  // The progress names the ground method and is plain lines: no redraws, no escape codes.
  EXPECT_NE(s.err.find("refined [##############################] 3/3"), std::string::npos) << s.err;
  EXPECT_EQ(s.err.find('\r'), std::string::npos) << s.err;
  EXPECT_EQ(s.err.find('\x1b'), std::string::npos) << s.err;
}

// Also `--config -`: the config comes from standard input.
TEST(CliStreams, RunJsonPrintsRunJsonOnStdout) {
  const fs::path out = process_scratch.root() / "json";
  const Streams s =
      run_shell(shell_command({kBinary, "run", "--config", "-", "--input", kDrive, "--frames",
                               "0:3", "--out", out.string(), "--json", "--quiet"}) +
                " < " + shell_quote(kConfig));
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(s.out, slurp(out / "run.json"));
  const nlohmann::json j = nlohmann::json::parse(s.out);
  EXPECT_EQ(j.at("frames").get<std::size_t>(), 3U);
  EXPECT_EQ(j.at("complete"), true);
  // The config read from stdin is the one used (the defaults' name is not HDL-64E).
  EXPECT_NE(slurp(out / "config.yaml").find("name: \"HDL-64E (KITTI)\""), std::string::npos);
}

TEST(CliStreams, WithoutConfigTheInputFolderMustHoldOne) {
  const Streams s = run_shell(shell_command(
      {kBinary, "run", "--input", kDrive, "--out", (process_scratch.root() / "none").string()}));
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("--config is required (the input " + kDrive + " holds no config.yaml"),
            std::string::npos)
      << s.err;
}

// run.json's command_line once dropped --save-map, --times, --force and --quiet and left a
// path with a space unquoted: pasted back, it ran something else or nothing.
TEST(CliStreams, RecordedCommandRunsAgainToTheSameBytes) {
  const fs::path out = process_scratch.root() / "with space" / "it's here";
  fs::create_directories(out.parent_path());
  const std::string first = run_words(out) + " --save-map --force --quiet --ground lego";
  ASSERT_EQ(run_shell(first).code, 0);
  const std::string recorded =
      nlohmann::json::parse(slurp(out / "run.json")).at("command_line").get<std::string>();
  EXPECT_EQ(recorded, "lidar_slam" + first.substr(shell_quote(kBinary).size()));
  const std::string trajectory = slurp(out / "trajectory.tum");
  const std::string map = slurp(out / "map.pcd");
  ASSERT_FALSE(map.empty());

  ASSERT_EQ(recorded.rfind("lidar_slam ", 0), 0U) << recorded;
  const Streams again = run_shell(shell_quote(kBinary) + recorded.substr(10));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(slurp(out / "trajectory.tum"), trajectory);
  EXPECT_EQ(slurp(out / "map.pcd"), map);
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "run.json")).at("command_line"), recorded);
}

TEST(ShellQuote, QuotesOnlyWhatAShellWouldSplitOrExpand) {
  EXPECT_EQ(shell_quote("runs/demo-1.yaml"), "runs/demo-1.yaml");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
  EXPECT_EQ(shell_command({"lidar_slam", "run", "--out", "x y"}), "lidar_slam run --out 'x y'");
}

Streams cli(const std::string& args) { return run_shell(shell_quote(kBinary) + " " + args); }

TEST(CliSurface, AnUnknownSubcommandIsNamedWithTheNearestOne) {
  const Streams typo = cli("evl --trajectory t.tum");
  EXPECT_EQ(typo.code, 2);
  EXPECT_EQ(typo.err.rfind("lidar_slam: error: unknown subcommand 'evl' (did you mean eval?)", 0),
            0U)
      << typo.err;
  const Streams far = cli("frobnicate");
  EXPECT_EQ(far.code, 2);
  EXPECT_NE(far.err.find("unknown subcommand 'frobnicate' (valid: run, eval, compare"),
            std::string::npos)
      << far.err;
  EXPECT_EQ(far.err.find("A subcommand is required"), std::string::npos) << far.err;
}

TEST(CliSurface, AnUnknownOptionIsNamedBeforeAMissingRequiredOne) {
  const Streams bogus = cli("run --bogus");
  EXPECT_EQ(bogus.code, 2);
  EXPECT_NE(bogus.err.find("run: unknown option '--bogus'"), std::string::npos) << bogus.err;
  EXPECT_EQ(bogus.err.find("--config is required"), std::string::npos) << bogus.err;
  const Streams typo = cli("compare --config c.yaml --input x --forse --clock-offset -0.5");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("compare: unknown option '--forse' (did you mean --force?)"),
            std::string::npos)
      << typo.err;
}

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// The defaults --help shows are read back from the option struct the command fills.
TEST(CliSurface, HelpShowsTheRealDefaultsAndTheSubcommandsOwnExamples) {
  const EvalOptions defaults;
  for (const std::string command : {"eval", "compare"}) {
    const Streams help = cli(command + " --help");
    EXPECT_EQ(help.code, 0) << help.err;
    EXPECT_NE(help.out.find("--first-metres FLOAT=" + number_text(defaults.first_metres)),
              std::string::npos)
        << help.out;
    EXPECT_NE(help.out.find("--max-gap FLOAT=" + number_text(defaults.max_gap_s)),
              std::string::npos)
        << help.out;
    EXPECT_NE(help.out.find("--align TEXT:{"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("=" + defaults.align), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("Examples:\n  lidar_slam " + command + " "), std::string::npos)
        << help.out;
    EXPECT_EQ(help.out.find("lidar_slam simulate --scenario"), std::string::npos) << help.out;
  }
  const Streams eval = cli("eval --help");
  EXPECT_NE(eval.out.find("--rpe-delta FLOAT=" + number_text(defaults.rpe_delta_m)),
            std::string::npos)
      << eval.out;
}

TEST(NearestWord, PicksTheClosestAndRefusesFarGuesses) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(edit_distance("", "abc"), 3U);
  EXPECT_EQ(nearest_word("--forse", {"--frames", "--force", "--config"}), "--force");
  EXPECT_EQ(nearest_word("frobnicate", {"run", "eval", "compare"}), "");
}

}  // namespace
}  // namespace lidar_slam
