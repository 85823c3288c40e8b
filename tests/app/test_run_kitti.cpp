// The real KITTI drive through run_slam, once for the whole file (about 10 s of CPU).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lidar_slam/app/run_job.h"
#include "oxts_reference.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml";

// --ground refined: end-point drift measured 0.581 % of the 71.3 m path (0.414 m; the
// reference itself is only good to about 0.5 m, see the drive's SOURCE.md). The gate is the
// issue's target, 0.6 %: the run is deterministic, so only a real change moves it.
constexpr double kDriftBaselinePercent = 0.581;
constexpr double kDriftGatePercent = 0.6;

class KittiRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / ("lidar_slam_test_run_kitti_" + std::to_string(getpid()));
    fs::remove_all(out_);
    RunRequest request;
    request.input = kDrive;
    request.out_dir = out_.string();
    request.ground_method = "refined";
    request.quiet = true;
    summary_ = run_slam(load_config(kConfig), request);
    reference_ = testing::load_oxts_reference(kDrive);
  }
  static void TearDownTestSuite() { fs::remove_all(out_); }

  static fs::path out_;
  static RunSummary summary_;
  static testing::OxtsReference reference_;
};
fs::path KittiRun::out_;
RunSummary KittiRun::summary_;
testing::OxtsReference KittiRun::reference_;

TEST_F(KittiRun, ProcessesAllFramesAndWritesTheResultsFolder) {
  EXPECT_EQ(summary_.frames, 154U);
  EXPECT_TRUE(summary_.complete);
  for (const char* name :
       {"trajectory.tum", "trajectory.kitti", "times.txt", "config.yaml", "run.json"}) {
    EXPECT_TRUE(fs::exists(out_ / name)) << name;
  }
  std::ifstream in(out_ / "run.json");
  const nlohmann::json run = nlohmann::json::parse(in);
  EXPECT_EQ(run["frames"], 154);
  EXPECT_EQ(run["complete"], true);
  EXPECT_EQ(run["ground_method"], "refined");
  EXPECT_GT(run["peak_rss_mb"].get<double>(), 1.0);
  EXPECT_GT(run["stage_ms"]["odometry"]["mean"].get<double>(), 0.0);
  for (const auto& pose : summary_.trajectory) ASSERT_TRUE(pose.pose.matrix().allFinite());
}

TEST_F(KittiRun, PathLengthWithinThreePercentOfTheOxtsPath) {
  EXPECT_NEAR(reference_.path_length, 71.3, 0.1);  // the reference helper itself
  EXPECT_NEAR(summary_.path_length_m, reference_.path_length, 0.03 * reference_.path_length);
}

TEST_F(KittiRun, EndPointDriftBelowTheTargetOfPointSixPercent) {
  const double error = testing::end_point_error(reference_, summary_.trajectory);
  const double percent = 100.0 * error / reference_.path_length;
  RecordProperty("drift_percent", std::to_string(percent));
  std::cout << "drift vs OXTS INS: " << error << " m = " << percent << " % (baseline "
            << kDriftBaselinePercent << " %)\n";
  EXPECT_LT(percent, kDriftGatePercent);
}

}  // namespace
}  // namespace lidar_slam
