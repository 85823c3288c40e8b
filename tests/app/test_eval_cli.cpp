// `lidar_slam eval` end to end through the binary: files written, exit codes, the gate.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "integration/cli_process.h"
#include "lidar_slam/eval/reference.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/kitti_calib.h"
#include "lidar_slam/io/trajectory_io.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr
};

CliRun run(const std::string& args) {
  // One log per process: CTest runs the tests of this file in parallel processes.
  const std::string log =
      ::testing::TempDir() + "/eval_cli_output_" + std::to_string(::getpid()) + ".txt";
  const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " " + args + " > " + log + " 2>&1";
  CliRun r;
  r.code = lidar_slam::testing::shell_exit_code(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  r.out = text.str();
  return r;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// The figures a re-evaluation on an exported reference must reproduce: a drift, the ATE,
/// the RPE with its pairs and the KITTI segments, to 1e-6 m (the TUM file keeps positions
/// exactly and quaternions to 9 digits: 1e-8 m over a 10 m pair).
void expect_same_figures(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"distance_m", "final_drift_m", "horizontal_drift_m", "vertical_drift_m",
                          "ate_rmse_m", "ate_mean_m", "ate_max_m"}) {
    EXPECT_NEAR(a[key].get<double>(), b[key].get<double>(), 1e-6) << key;
  }
  EXPECT_EQ(a["reference"]["frames_matched"], b["reference"]["frames_matched"]);
  EXPECT_EQ(a["rpe"]["pairs"], b["rpe"]["pairs"]);
  EXPECT_NEAR(a["rpe"]["rmse_m"].get<double>(), b["rpe"]["rmse_m"].get<double>(), 1e-6);
  EXPECT_EQ(a["kitti_segments"]["segments"], b["kitti_segments"]["segments"]);
  EXPECT_NEAR(a["kitti_segments"]["translation_pct"].get<double>(),
              b["kitti_segments"]["translation_pct"].get<double>(), 1e-6);
}

/// 100 m straight east at 10 Hz; the estimate has a 1 % scale error.
class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("eval_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Trajectory gt, est;
    for (int i = 0; i <= 200; ++i) {
      StampedPose p;
      p.stamp = 1000.0 + 0.1 * i;
      p.pose.translation() = Eigen::Vector3d(0.5 * i, 0.0, 0.0);
      gt.push_back(p);
      p.stamp = 0.1 * i;  // the estimate's clock starts at 0
      p.pose.translation() *= 1.01;
      est.push_back(p);
    }
    write_tum((dir_ / "gt.tum").string(), gt);
    write_tum((dir_ / "est.tum").string(), est);
    base_ = "eval --trajectory " + (dir_ / "est.tum").string() + " --gt-poses " +
            (dir_ / "gt.tum").string() + " --clock-offset 1000 ";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string base_;
};

TEST_F(EvalCli, WritesResultsWithTheRequiredFields) {
  const fs::path out = dir_ / "out";
  const CliRun r = run(base_ + "--method lego --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("1.000 %"), std::string::npos) << r.out;
  for (const char* f : {"result.json", "errors.csv", "report.md", "trajectories.svg",
                        "error_over_distance.svg", "config.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const auto j = read_json(out / "result.json");
  EXPECT_NEAR(j["distance_m"].get<double>(), 100.0, 1e-6);
  EXPECT_NEAR(j["final_drift_m"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(j["drift_pct"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(j["horizontal_drift_m"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(j["vertical_drift_m"].get<double>(), 0.0, 1e-6);
  EXPECT_TRUE(j.contains("ate_rmse_m"));
  EXPECT_EQ(j["alignment"]["mode"], "origin");
  EXPECT_EQ(j["reference"]["kind"], "poses");
  EXPECT_EQ(j["reference"]["frames_matched"], 201);
  EXPECT_EQ(j["reference"]["frames_unmatched"], 0);
  EXPECT_EQ(j["method"], "lego");
}

// Issue 23: --json prints result.json on stdout (and nothing else there), with --out or not.
TEST_F(EvalCli, JsonPrintsTheResultObjectOnStdout) {
  const fs::path out = dir_ / "json_out";
  const fs::path printed = dir_ / "stdout.json";
  auto eval_stdout = [&](const std::string& args) {
    const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " " + base_ + args + " > " +
                            printed.string() + " 2> /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(printed, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const std::string with_out = eval_stdout("--method lego --json --out " + out.string());
  std::ifstream written(out / "result.json", std::ios::binary);
  std::stringstream file;
  file << written.rdbuf();
  EXPECT_EQ(with_out, file.str());
  const auto j = nlohmann::json::parse(eval_stdout("--method lego --json"));
  EXPECT_NEAR(j["drift_pct"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(j["method"], "lego");
}

// Issue 23: --align none (evo's default) compares the trajectory as given: a 3 m offset at
// the start stays in the final error (origin alignment would remove it).
TEST_F(EvalCli, AlignNoneKeepsTheStartOffset) {
  Trajectory est = read_trajectory((dir_ / "est.tum").string());
  for (StampedPose& p : est) p.pose.translation().y() += 3.0;
  write_tum((dir_ / "shifted.tum").string(), est);
  const fs::path none = dir_ / "none", origin = dir_ / "origin";
  const std::string args = "eval --trajectory " + (dir_ / "shifted.tum").string() + " --gt-poses " +
                           (dir_ / "gt.tum").string() + " --clock-offset 1000 ";
  ASSERT_EQ(run(args + "--align none --out " + none.string()).code, 0);
  ASSERT_EQ(run(args + "--align origin --out " + origin.string()).code, 0);
  const auto j = read_json(none / "result.json");
  EXPECT_EQ(j["alignment"]["mode"], "none");
  EXPECT_NEAR(j["final_drift_m"].get<double>(), std::hypot(1.0, 3.0), 1e-6);
  EXPECT_NEAR(read_json(origin / "result.json")["final_drift_m"].get<double>(), 1.0, 1e-6);
}

// --export-reference writes the reference at the trajectory's own frame times (the clock offset
// undone), so evo pairs it 1:1 with est.tum, and eval on it with no offset gives the figures.
TEST_F(EvalCli, ExportedReferenceIsOnTheTrajectoryClockAndScoresTheSame) {
  const fs::path ref = dir_ / "ref.tum";
  const CliRun a =
      run(base_ + "--export-reference " + ref.string() + " --out " + (dir_ / "a").string());
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_NE(a.out.find("201 poses, TUM) to " + ref.string()), std::string::npos) << a.out;
  const Trajectory exported = read_tum(ref.string());
  const Trajectory est = read_tum((dir_ / "est.tum").string());
  ASSERT_EQ(exported.size(), est.size());
  for (std::size_t i = 0; i < est.size(); ++i) EXPECT_EQ(exported[i].stamp, est[i].stamp);
  EXPECT_NEAR(exported.back().pose.translation().x(), 100.0, 1e-12);  // gt.tum's, not est's
  const CliRun b = run("eval --trajectory " + (dir_ / "est.tum").string() + " --gt-poses " +
                       ref.string() + " --out " + (dir_ / "b").string());
  ASSERT_EQ(b.code, 0) << b.out;
  expect_same_figures(read_json(dir_ / "a" / "result.json"), read_json(dir_ / "b" / "result.json"));
}

TEST_F(EvalCli, NoMatchingTimestampsExplainsBothRanges) {
  const CliRun r = run("eval --trajectory " + (dir_ / "est.tum").string() + " --gt-poses " +
                       (dir_ / "gt.tum").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("no matching timestamps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.000 .. 20.000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1000.000 .. 1020.000"), std::string::npos) << r.out;
}

TEST_F(EvalCli, EstimatesTheClockOffset) {
  // A drive that turns and changes speed (a straight line at constant speed would make a time
  // shift indistinguishable from a position shift); the reference clock is 1000.237 s ahead.
  Trajectory gt, est;
  double yaw = 0.0, s = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    StampedPose p;
    p.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.pose.translation() =
        Eigen::Vector3d(10.0 * std::sin(0.03 * s), 10.0 - 10.0 * std::cos(0.03 * s), 0.0) +
        Eigen::Vector3d(s, 0.0, 0.0);
    p.stamp = t;
    est.push_back(p);
    p.stamp = t + 1000.237;
    gt.push_back(p);
    s += 0.1 * (3.0 + 2.0 * std::sin(0.5 * t));
    yaw += 0.01;
  }
  write_tum((dir_ / "curve_gt.tum").string(), gt);
  write_tum((dir_ / "curve_est.tum").string(), est);
  const CliRun r = run("eval --trajectory " + (dir_ / "curve_est.tum").string() + " --gt-poses " +
                       (dir_ / "curve_gt.tum").string() +
                       " --clock-offset 1000 --estimate-clock-offset --clock-search-range 0.5 "
                       "--out " +
                       (dir_ / "clock").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("estimated clock offset 1000.23"), std::string::npos) << r.out;
  const auto j = read_json(dir_ / "clock" / "result.json");
  EXPECT_NEAR(j["reference"]["clock_offset_s"].get<double>(), 1000.237, 2e-3);
  EXPECT_LT(j["final_drift_m"].get<double>(), 0.01);
}

TEST_F(EvalCli, MaxDriftPctGateExitsThreeNamingTheMethodAndMargin) {
  const CliRun bad = run(base_ + "--method refined --max-drift-pct 0.8");
  EXPECT_EQ(bad.code, 3) << bad.out;
  EXPECT_NE(bad.out.find("REGRESSION: refined"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("by 0.200 %"), std::string::npos) << bad.out;
  const CliRun good = run(base_ + "--method refined --max-drift-pct 1.5");
  EXPECT_EQ(good.code, 0) << good.out;
}

TEST_F(EvalCli, BaselineGateExitsThree) {
  std::ofstream(dir_ / "baseline.yaml") << "sequences:\n  line:\n"
                                           "    lego: {drift_pct: 0.5, tolerance_pct: 0.2}\n"
                                           "    gpf: {drift_pct: 1.0, tolerance_pct: 0.2}\n";
  const std::string gate = "--baseline " + (dir_ / "baseline.yaml").string() + " --sequence line";
  const CliRun bad = run(base_ + "--method lego " + gate);
  EXPECT_EQ(bad.code, 3) << bad.out;
  EXPECT_NE(bad.out.find("lego"), std::string::npos);
  EXPECT_NE(bad.out.find("by 0.300 %"), std::string::npos) << bad.out;
  EXPECT_EQ(run(base_ + "--method gpf " + gate).code, 0);
  // A sequence the baseline does not know is an input error, not a silent pass.
  EXPECT_EQ(run(base_ + "--method gpf --baseline " + (dir_ / "baseline.yaml").string() +
                " --sequence nope")
                .code,
            2);
}

TEST_F(EvalCli, BadInputsAreUsageOrInputErrors) {
  EXPECT_EQ(run("eval --trajectory " + (dir_ / "est.tum").string()).code, 2);  // no reference
  EXPECT_EQ(run(base_ + "--align best").code, 2);
  std::ofstream(dir_ / "broken.tum") << "1 2 3\n";
  const CliRun r = run("eval --trajectory " + (dir_ / "broken.tum").string() + " --gt-poses " +
                       (dir_ / "gt.tum").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("broken.tum"), std::string::npos) << r.out;
}

// The real drive, with a trajectory built from the OXTS record itself (LiDAR poses relative
// to the first frame, times from oxts/timestamps.txt): independent of the SLAM.
class EvalCliRealDrive : public ::testing::Test {
 protected:
  void SetUp() override {
    drive_ = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
    if (!fs::is_directory(drive_ + "/oxts")) GTEST_SKIP() << "no data at " << drive_;
    dir_ = fs::path(::testing::TempDir()) / ("eval_cli_kitti_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    Reference ref = oxts_gps_reference(read_gps_log(drive_ + "/oxts", {FixQuality::kNone}));
    const auto calib = find_kitti_calib(drive_, "calib_imu_to_velo.txt");
    move_reference_to_body(ref, read_kitti_rigid_calib(*calib).inverse(), "calib");
    Trajectory t;
    const Eigen::Isometry3d first_inv = ref.samples.front().pose().inverse();
    for (const auto& s : ref.samples) t.push_back({s.stamp, first_inv * s.pose()});
    write_tum((dir_ / "oxts_lidar.tum").string(), t);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string drive_;
  fs::path dir_;
};

TEST_F(EvalCliRealDrive, GpsReferenceIs69Point4AndInsAbout71Point3Metres) {
  const std::string base = "eval --config " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                           "/configs/hdl64e_kitti.yaml --trajectory " +
                           (dir_ / "oxts_lidar.tum").string() + " --gps " + drive_ + "/oxts";
  const CliRun gps = run(base + " --reference gps --out " + (dir_ / "gps").string());
  ASSERT_EQ(gps.code, 0) << gps.out;
  const auto jg = read_json(dir_ / "gps" / "result.json");
  EXPECT_EQ(std::round(jg["distance_m"].get<double>() * 10.0) / 10.0, 69.4);
  EXPECT_LT(jg["final_drift_m"].get<double>(), 1e-3);  // it is the reference itself
  EXPECT_EQ(jg["reference"]["kind"], "oxts-gps");
  EXPECT_EQ(jg["reference"]["frames_matched"], 154);
  EXPECT_NE(jg["reference"]["body"].get<std::string>().find("calib_imu_to_velo.txt"),
            std::string::npos);
  EXPECT_TRUE(jg["reference_accuracy"]["drift_within_uncertainty"].get<bool>());

  const CliRun ins = run(base + " --reference ins --out " + (dir_ / "ins").string());
  ASSERT_EQ(ins.code, 0) << ins.out;
  const auto ji = read_json(dir_ / "ins" / "result.json");
  EXPECT_NEAR(ji["distance_m"].get<double>(), 71.3, 0.1);
  EXPECT_EQ(ji["reference"]["kind"], "oxts-ins");
  // The GPS-built trajectory against the INS reference: the two disagree by ~2.3 m.
  EXPECT_NEAR(ji["final_drift_m"].get<double>(), 2.3, 0.3);
}

// The KITTI INS reference as eval uses it (integrated velocities, IMU-to-LiDAR calib, 10 Hz
// OXTS interpolated at the frames) written out and read back as ground-truth poses: the same
// figures, so evo can recompute them from ref.tum and the trajectory.
TEST_F(EvalCliRealDrive, ExportedInsReferenceScoresTheSameAsTheOxtsLog) {
  const std::string base = "eval --config " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                           "/configs/hdl64e_kitti.yaml --trajectory " +
                           (dir_ / "oxts_lidar.tum").string();
  const fs::path ref = dir_ / "ref.tum";
  const CliRun ins = run(base + " --gps " + drive_ + "/oxts --reference ins --export-reference " +
                         ref.string() + " --out " + (dir_ / "ins").string());
  ASSERT_EQ(ins.code, 0) << ins.out;
  const CliRun again =
      run(base + " --gt-poses " + ref.string() + " --out " + (dir_ / "re").string());
  ASSERT_EQ(again.code, 0) << again.out;
  const auto a = read_json(dir_ / "ins" / "result.json");
  const auto b = read_json(dir_ / "re" / "result.json");
  EXPECT_NEAR(a["final_drift_m"].get<double>(), 2.3, 0.3);  // not the trivial zero
  expect_same_figures(a, b);
  EXPECT_EQ(b["alignment"]["mode"], a["alignment"]["mode"]);
}

/// Positions of a TUM file keyed by their stamp as written (the test's own reader, not
/// read_tum: the check below must not share the project's code).
std::map<std::string, Eigen::Vector3d> tum_positions(const fs::path& path) {
  std::map<std::string, Eigen::Vector3d> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string stamp;
    Eigen::Vector3d p;
    fields >> stamp >> p.x() >> p.y() >> p.z();
    out[stamp] = p;
  }
  return out;
}

/// evo's APE (`evo_ape tum ref est -a`, translation part) written again: frames paired by equal
/// stamps, the estimate moved by the least-squares rigid fit (Eigen's Umeyama, no scale), the
/// RMSE of the position differences.
double independent_ape_rmse(const fs::path& reference, const fs::path& estimate) {
  const auto ref = tum_positions(reference);
  const auto est = tum_positions(estimate);
  std::vector<Eigen::Vector3d> a, b;
  for (const auto& [stamp, p] : est) {
    const auto it = ref.find(stamp);
    if (it == ref.end()) continue;
    a.push_back(p);
    b.push_back(it->second);
  }
  Eigen::Matrix3Xd src(3, a.size()), dst(3, b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = a[i];
    dst.col(static_cast<Eigen::Index>(i)) = b[i];
  }
  const Eigen::Matrix4d t = Eigen::umeyama(src, dst, false);
  const Eigen::Matrix3Xd moved =
      (t.topLeftCorner<3, 3>() * src).colwise() + t.topRightCorner<3, 1>();
  return std::sqrt((moved - dst).colwise().squaredNorm().mean());
}

// The cross-check: the exported reference and the trajectory through an APE written
// here, not the project's, give eval's own SE(3)-aligned ATE to 1e-6 m.
TEST_F(EvalCliRealDrive, ExportedReferenceGivesEvalsAteThroughAnIndependentApe) {
  const fs::path ref = dir_ / "ref.tum";
  const fs::path est = dir_ / "oxts_lidar.tum";
  const CliRun ins = run("eval --config " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                         "/configs/hdl64e_kitti.yaml --trajectory " + est.string() + " --gps " +
                         drive_ + "/oxts --reference ins --align se3 --export-reference " +
                         ref.string() + " --out " + (dir_ / "se3").string());
  ASSERT_EQ(ins.code, 0) << ins.out;
  const auto j = read_json(dir_ / "se3" / "result.json");
  ASSERT_EQ(tum_positions(ref).size(), 154u);
  const double ate = j["ate_rmse_m"].get<double>();
  EXPECT_GT(ate, 0.1);  // the GPS-built path against the INS one: not the trivial zero
  EXPECT_NEAR(independent_ape_rmse(ref, est), ate, 1e-6);
}

TEST_F(EvalCliRealDrive, InsReportSaysTheAttitudeCameFromTheReferenceAndTheErrorFromVelAccuracy) {
  const CliRun ins =
      run("eval --config " + std::string(LIDAR_SLAM_SOURCE_DIR) +
          "/configs/hdl64e_kitti.yaml --trajectory " + (dir_ / "oxts_lidar.tum").string() +
          " --gps " + drive_ + "/oxts --reference ins --out " + (dir_ / "ins").string());
  ASSERT_EQ(ins.code, 0) << ins.out;
  const auto j = read_json(dir_ / "ins" / "result.json");
  EXPECT_EQ(j["start_attitude"]["source"], "reference");
  // The record's vel_accuracy (0.025-0.078 m/s) integrated over its 15.8 s, not the fixes'
  // pos_accuracy (0.30-0.52 m at each end, 0.87 m combined).
  EXPECT_NEAR(j["final_drift_m_uncertainty"].get<double>(), 0.756, 0.001);
  EXPECT_NEAR(j["vertical_drift_m_uncertainty"].get<double>(), 0.756, 0.001);
  std::ifstream in(dir_ / "ins" / "report.md");
  std::stringstream report;
  report << in.rdbuf();
  EXPECT_NE(report.str().find("(reference): taken from the reference's orientation"),
            std::string::npos)
      << report.str();
  EXPECT_NE(report.str().find("vel_accuracy (north/east) integrated from the start"),
            std::string::npos)
      << report.str();
}

}  // namespace
}  // namespace lidar_slam
