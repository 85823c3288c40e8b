// `lidar_slam compare` end to end on a short simulated sequence: the files, determinism, and
// the gate's exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "lidar_slam/io/trajectory_io.h"

#include "integration/cli_process.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;
};

CliRun run(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string(LIDAR_SLAM_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  CliRun r;
  r.code = lidar_slam::testing::shell_exit_code(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  r.out = text.str();
  return r;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CompareCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(::testing::TempDir()) / ("compare_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const CliRun sim =
        run("simulate --scenario " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                "/data_samples/scenarios/demo.yaml --frames 20 --out " + (dir_ / "demo").string(),
            dir_ / "sim.log");
    sim_ok_ = sim.code == 0;
    sim_log_ = sim.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override { ASSERT_TRUE(sim_ok_) << sim_log_; }

  /// quiet = false: progress on stderr; config = false: no --config, the demo's own is used.
  static std::string args(const std::string& out, const std::string& methods = "lego,gpf",
                          bool quiet = true, bool config = true) {
    const fs::path demo = dir_ / "demo";
    return "compare" + (config ? " --config " + (demo / "config.yaml").string() : "") +
           " --input " + demo.string() + " --gt-poses " + (demo / "poses.tum").string() +
           " --methods " + methods + (quiet ? " --quiet" : "") + " --out " + (dir_ / out).string();
  }
  static fs::path dir_;
  static bool sim_ok_;
  static std::string sim_log_;
};
fs::path CompareCli::dir_;
bool CompareCli::sim_ok_ = false;
std::string CompareCli::sim_log_;

TEST_F(CompareCli, WritesTheTablePlotsAndReportDeterministically) {
  const char* const kStable[] = {
      "report.md",       "trajectories.svg",         "error_over_distance.svg", "lego/result.json",
      "lego/errors.csv", "gpf/result.json",          "gpf/trajectory.tum",      "config.yaml",
      "axis_error.svg",  "lego/error_along_path.svg"};
  const fs::path ref = dir_ / "ref.tum";
  const std::string command = args("a") + " --force --export-reference " + ref.string();
  // --force both times: the same command line (it is part of report.md), twice.
  const CliRun a = run(command, dir_ / "a.log");
  ASSERT_EQ(a.code, 0) << a.out;
  std::map<std::string, std::string> first;
  for (const char* f : kStable) first[f] = slurp(dir_ / "a" / f);
  const std::string exported = slurp(ref);
  const CliRun b = run(command, dir_ / "b.log");
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_EQ(slurp(ref), exported);
  // The reference as lego's frames matched it, at lego's own frame times.
  const Trajectory ref_poses = read_tum(ref.string());
  const Trajectory lego = read_tum((dir_ / "a" / "lego" / "trajectory.tum").string());
  ASSERT_EQ(ref_poses.size(), lego.size());
  for (std::size_t i = 0; i < lego.size(); ++i) EXPECT_EQ(ref_poses[i].stamp, lego[i].stamp);

  const std::string csv = slurp(dir_ / "a" / "table.csv");
  EXPECT_EQ(
      csv.rfind(
          "method,distance_m,drift_m,drift_m_uncertainty,drift_pct,drift_pct_uncertainty,"
          "horizontal_m,horizontal_m_uncertainty,vertical_m,vertical_m_uncertainty,ate_rmse_m,"
          "hz,frames_matched,frames\n",
          0),
      0u)
      << csv;
  EXPECT_NE(csv.find("\nlego,"), std::string::npos);
  EXPECT_NE(csv.find("\ngpf,"), std::string::npos);
  const std::string md = slurp(dir_ / "a" / "table.md");
  EXPECT_NE(md.find("| METHOD | DISTANCE (m) | DRIFT (m) | PERCENTAGE |"), std::string::npos);
  const auto table = nlohmann::json::parse(slurp(dir_ / "a" / "table.json"));
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table[0]["method"], "lego");
  EXPECT_GT(table[0]["distance_m"].get<double>(), 1.0);

  // Everything but the wall-clock tables (and the run's own run.json) is byte-identical.
  for (const char* f : kStable) {
    EXPECT_FALSE(first[f].empty()) << f;
    EXPECT_EQ(first[f], slurp(dir_ / "a" / f)) << f << " differs between runs";
  }
  const std::string svg = slurp(dir_ / "a" / "trajectories.svg");
  EXPECT_NE(svg.find(">lego<"), std::string::npos);
  EXPECT_NE(svg.find(">gpf<"), std::string::npos);
  EXPECT_NE(svg.find("start / end"), std::string::npos);
  const std::string report = slurp(dir_ / "a" / "report.md");
  EXPECT_NE(report.find("[table.md](table.md)"), std::string::npos);
  EXPECT_NE(report.find("![trajectories](trajectories.svg)"), std::string::npos);
  const auto result = nlohmann::json::parse(slurp(dir_ / "a" / "lego" / "result.json"));
  EXPECT_EQ(result["reference"]["kind"], "poses");
  EXPECT_EQ(result["alignment"]["mode"], "origin");
}

TEST_F(CompareCli, GateExitsThreeNamingTheMethod) {
  // Any real drift is above 0 %: both methods regress.
  // Without --config: the sequence folder's own config.yaml (simulate wrote it) is used.
  const CliRun r =
      run(args("gate", "lego,gpf", false, false) + " --max-drift-pct 0", dir_ / "gate.log");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("REGRESSION: lego"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("REGRESSION: gpf"), std::string::npos) << r.out;
  // Issue 23: in a log (not a terminal) the progress is plain lines naming the method, no
  // carriage-return redraws or escape codes.
  EXPECT_NE(r.out.find("lego [#"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gpf [#"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
}

// Issue 23: --json prints the result object alone on stdout: compare's table.json, and
// ground's (same demo, 3 frames).
TEST_F(CompareCli, JsonPrintsTheTableOnStdoutForCompareAndGround) {
  const fs::path printed = dir_ / "json.stdout";
  auto stdout_of = [&](const std::string& command) {
    const std::string cmd =
        std::string(LIDAR_SLAM_BINARY) + " " + command + " > " + printed.string() + " 2> /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return slurp(printed);
  };
  const std::string table = stdout_of(args("json", "lego") + " --json");
  EXPECT_EQ(table, slurp(dir_ / "json" / "table.json"));
  EXPECT_EQ(nlohmann::json::parse(table).at(0).at("method"), "lego");
  const fs::path demo = dir_ / "demo";
  const std::string ground =
      stdout_of("ground --input " + demo.string() + " --frames 0:3 --methods lego --quiet --json" +
                " --out " + (dir_ / "ground").string());
  EXPECT_EQ(ground, slurp(dir_ / "ground" / "table.json"));
  EXPECT_FALSE(nlohmann::json::parse(ground).empty());
}

// A position-only reference (the demo's RTK NMEA log) is exported as the antenna's positions,
// in local ENU, with identity rotations that a header line says carry nothing.
TEST_F(CompareCli, ExportedPositionOnlyReferenceSaysItsRotationsCarryNothing) {
  const fs::path demo = dir_ / "demo";
  const fs::path ref = dir_ / "nmea_ref.tum";
  const CliRun r =
      run("eval --config " + (demo / "config.yaml").string() + " --trajectory " +
              (demo / "poses.tum").string() + " --gps " + (demo / "gps.nmea").string() +
              " --export-reference " + ref.string() + " --json",
          dir_ / "nmea.log");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string text = slurp(ref);
  EXPECT_NE(text.find("# lidar_slam reference as associated: nmea from "), std::string::npos)
      << text;
  EXPECT_NE(text.find("the rotations are the identity and carry nothing"), std::string::npos)
      << text;
  EXPECT_NE(text.find("# frame: local ENU"), std::string::npos) << text;
  const Trajectory exported = read_tum(ref.string());
  const auto result = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  ASSERT_EQ(exported.size(), result["reference"]["frames_matched"].get<std::size_t>());
  for (const auto& p : exported) EXPECT_TRUE(p.pose.linear().isIdentity(1e-9));
}

TEST_F(CompareCli, UnknownMethodIsAUsageError) {
  const CliRun r = run(args("bad", "lego,best"), dir_ / "bad.log");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("best"), std::string::npos);
}

}  // namespace
}  // namespace lidar_slam
