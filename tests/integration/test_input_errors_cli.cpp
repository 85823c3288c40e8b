// Bad input files through the CLI as a user meets them: exit 2 and a message naming the file
// and the line, never a crash, an internal error or a figure computed from garbage.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_process.h"
#include "lidar_slam/io/nmea_sentence.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml";
const std::string kCorpus = std::string(LIDAR_SLAM_SOURCE_DIR) + "/tests/fuzz/corpus";

fs::path scratch(const std::string& name) { return testing::scratch_dir("input_errors_cli", name); }

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

using Outcome = testing::CliOutcome;

Outcome run_cli(const std::vector<std::string>& args) { return testing::run_to_end(args); }

// Issue 26: this 121-byte PCD made `lidar_slam run` die of a segfault inside PCL (exit 139).
TEST(InputErrorsCli, RunOnTheIssue26PcdIsExit2AtFileAndLine) {
  const fs::path dir = scratch("issue26");
  fs::create_directories(dir / "scans");
  const fs::path scan = dir / "scans" / "000000.pcd";
  fs::copy_file(kCorpus + "/fuzz_pcd/issue26_points0_segfault.pcd", scan);
  const Outcome o = run_cli({"run", "--quiet", "--config", kConfig, "--input",
                             (dir / "scans").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(scan.string() + ":7: "), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
}

// A 10 s drive east at 1 m/s as a TUM trajectory, and the NMEA log of it (no RMC: the stamps
// are seconds of the day, 12:00:00 to 12:00:10) with `bad_latitude` in the GGA of 12:00:04.
void write_drive(const fs::path& dir, const std::string& bad_latitude) {
  std::string tum, nmea;
  for (int s = 0; s <= 10; ++s) {
    tum += std::to_string(43200 + s) + " " + std::to_string(s) + " 0 0 0 0 0 1\n";
    char minutes[32];
    std::snprintf(minutes, sizeof minutes, "%07.4f", 25.0 + s * 60.0 / 73000.0);
    const std::string lat = s == 4 ? bad_latitude : "4900.0000";
    nmea += nmea_frame("GPGGA,1200" + std::string(s < 10 ? "0" : "") + std::to_string(s) + ".00," +
                       lat + ",N,008" + minutes + ",E,4,12,0.7,112.5,M,,M,,") +
            "\n";
  }
  write_text(dir / "trajectory.tum", tum);
  write_text(dir / "gps.nmea", nmea);
}

// Issue 22: "9000.5,N" read as latitude 90.008 deg, GeographicLib made it NaN, and eval
// printed "final drift nan m (0.000 %)" with exit 0.
TEST(InputErrorsCli, EvalWithALatitudePastThePoleIsExit2AtFileAndLine) {
  const fs::path dir = scratch("pole");
  write_drive(dir, "9000.5");
  const Outcome o = run_cli({"eval", "--trajectory", (dir / "trajectory.tum").string(), "--gps",
                             (dir / "gps.nmea").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find((dir / "gps.nmea").string() + ":5: latitude 90.0083"), std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("nan"), std::string::npos) << o.err;
}

// Issue 22: a map used as a key in the baseline made yaml-cpp throw (exit 1, internal error).
TEST(InputErrorsCli, BaselineWithAMapAsKeyIsExit2AtFileAndLine) {
  const fs::path dir = scratch("baseline");
  write_drive(dir, "4900.0000");
  const fs::path baseline = dir / "baseline.yaml";
  write_text(baseline, "sequences:\n  ? {a: b}\n  : {lego: {drift_pct: 1, tolerance_pct: 1}}\n");
  const Outcome o = run_cli({"eval", "--trajectory", (dir / "trajectory.tum").string(), "--gps",
                             (dir / "gps.nmea").string(), "--baseline", baseline.string(), "--out",
                             (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(baseline.string() + ":2: "), std::string::npos) << o.err;
}

// Issue 22: an OXTS record file named with 21 digits made std::stoull throw (exit 1).
TEST(InputErrorsCli, OxtsRecordNamedWithTwentyOneDigitsIsExit2NamingTheFile) {
  const fs::path dir = scratch("oxts");
  std::string record = "49.011 8.4228 112.8";
  for (int i = 3; i < 30; ++i) record += i >= 25 && i <= 27 ? " 4" : " 0.1";
  write_text(dir / "oxts" / "data" / "0000000000.txt", record + "\n");
  const fs::path odd = dir / "oxts" / "data" / "123456789012345678901.txt";
  write_text(odd, record + "\n");
  write_text(dir / "oxts" / "timestamps.txt", "2011-09-26 13:02:25.96\n2011-09-26 13:02:26.06\n");
  write_text(dir / "trajectory.tum", "1317042145.96 0 0 0 0 0 0 1\n");
  const Outcome o = run_cli({"eval", "--trajectory", (dir / "trajectory.tum").string(), "--gps",
                             (dir / "oxts").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(odd.string() + ": "), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
}

// Issue 22 defect 5: the cross-field config checks ran on the parsed struct and named only the
// file; now the line of the first key the failed check reads.
TEST(InputErrorsCli, ConfigCrossFieldErrorsNameTheirLine) {
  const fs::path dir = scratch("config_line");
  const fs::path ranges = dir / "ranges.yaml";
  write_text(ranges,
             "# ranges the wrong way round\nsensor:\n  min_range: 50.0\n  max_range: 20.0\n");
  const fs::path loss = dir / "loss.yaml";
  write_text(loss, "mapping:\n  robust_loss: tukey\n");
  for (const auto& [config, where] :
       {std::pair{ranges, ranges.string() + ":3: sensor.min_range must be below"},
        std::pair{loss, loss.string() + ":2: mapping.robust_loss 'tukey'"}}) {
    const Outcome o = run_cli({"run", "--quiet", "--config", config.string(), "--input",
                               (dir / "none").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find(where), std::string::npos) << o.err;
  }
}

// Issue 22 defect 5: the scenario's cross-field checks named no line either.
TEST(InputErrorsCli, ScenarioCrossFieldErrorNamesItsLine) {
  const fs::path dir = scratch("scenario_line");
  const fs::path scenario = dir / "bad.yaml";
  write_text(scenario,
             "name: bad\nsensor:\n  model: vlp16\n  min_range: 1.0\n  max_range: 0.5\n"
             "path:\n  waypoints: [{x: 0, y: 0}, {x: 10, y: 0}]\nstart_time: \"2024-05-01\"\n");
  const Outcome o =
      run_cli({"simulate", "--scenario", scenario.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(scenario.string() + ":4: sensor.min_range must be below"), std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A bad value in a baseline entry names its line (the reader had it before defect 5 was filed;
// kept here so that the four input kinds are checked through the CLI alike).
TEST(InputErrorsCli, BaselineValueErrorNamesItsLine) {
  const fs::path dir = scratch("baseline_value");
  write_drive(dir, "4900.0000");
  const fs::path baseline = dir / "baseline.yaml";
  write_text(baseline,
             "sequences:\n  drive:\n    lego:\n      drift_pct: 1.0\n"
             "      tolerance_pct: .nan\n");
  const Outcome o = run_cli({"eval", "--trajectory", (dir / "trajectory.tum").string(), "--gps",
                             (dir / "gps.nmea").string(), "--baseline", baseline.string(), "--out",
                             (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(baseline.string() + ":5: "), std::string::npos) << o.err;
}

// Issue 22 defect 5: a times file with more lines than frames named no line; now the first
// time without a frame, and for too few times the line where the next one belongs.
TEST(InputErrorsCli, FrameTimesCountMismatchNamesTheLine) {
  const fs::path dir = scratch("times_line");
  fs::create_directories(dir / "scans");
  const float point[4] = {5.0F, 0.0F, 0.0F, 0.5F};
  for (const char* name : {"000000.bin", "000001.bin"}) {
    std::ofstream(dir / "scans" / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(point), sizeof point);
  }
  const fs::path more = dir / "more.txt";
  write_text(more, "0.0\n0.1\n\n0.2\n");
  const fs::path fewer = dir / "fewer.txt";
  write_text(fewer, "0.0\n");
  for (const auto& [times, where] : {std::pair{more, more.string() + ":4: 3 times for 2 frames"},
                                     std::pair{fewer, fewer.string() + ":2: 1 times for 2"}}) {
    const Outcome o =
        run_cli({"run", "--quiet", "--config", kConfig, "--input", (dir / "scans").string(),
                 "--times", times.string(), "--out", (dir / "out").string()});
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_NE(o.err.find(where), std::string::npos) << o.err;
  }
}

}  // namespace
}  // namespace lidar_slam
