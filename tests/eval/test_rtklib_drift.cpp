// An RTKLIB .pos written from KITTI drive 0005's OXTS (known Q values) gives the same drift
// as the NMEA log of the same positions, for a trajectory that drifts on purpose.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "io/rtklib_pos_fixture.h"
#include "lidar_slam/eval/evaluate.h"
#include "lidar_slam/eval/reference.h"
#include "lidar_slam/io/gps_writer.h"
#include "lidar_slam/io/rtklib_pos.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";

TEST(RtklibDrift, PosAndNmeaOfTheSamePositionsGiveTheSameDrift) {
  if (!fs::is_directory(kDrive + "/oxts")) GTEST_SKIP() << "no data at " << kDrive;
  std::vector<GpsFix> fixes = read_gps_log(kDrive).fixes;
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    fixes[i].fix = fix_from_rtklib_q(testing::fixture_q(i));
    fixes[i].accuracy_m = testing::fixture_sigma(testing::fixture_q(i));
  }
  const fs::path dir =
      fs::path(LIDAR_SLAM_DATA_DIR).parent_path() / "test_scratch" / "rtklib_drift";
  fs::create_directories(dir);
  testing::write_rtklib_pos((dir / "a.pos").string(), fixes, testing::PosStyle::kGpstLatLon, 15);
  write_nmea((dir / "a.nmea").string(), fixes);
  const GpsLog pos = read_gps_log((dir / "a.pos").string());
  const GpsLog nmea = read_gps_log((dir / "a.nmea").string());
  // A trajectory 2 % long and turning 1 degree away from the OXTS path.
  Trajectory trajectory;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.0175, Eigen::Vector3d::UnitZ()).matrix();
  for (const GpsFix& f : nmea.fixes) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = 1.02 * (turn * (f.enu - nmea.fixes.front().enu));
    trajectory.push_back({f.stamp, pose});
  }
  const EvalSettings settings;
  const EvalResult a = evaluate(trajectory, position_reference(pos), settings);
  const EvalResult b = evaluate(trajectory, position_reference(nmea), settings);
  EXPECT_GT(a.drift.final_drift_m, 0.5);  // the drift is there to be measured
  EXPECT_NEAR(a.drift.final_drift_m, b.drift.final_drift_m, 1e-3);
  EXPECT_NEAR(a.drift.drift_pct, b.drift.drift_pct, 1e-3);
  EXPECT_NEAR(a.ate.rmse_m, b.ate.rmse_m, 1e-3);
  EXPECT_EQ(a.accuracy_end.fix, b.accuracy_end.fix);
  EXPECT_NEAR(a.reference_uncertainty_m, b.reference_uncertainty_m, 1e-3);
  std::cout << "drift from .pos " << a.drift.final_drift_m << " m (" << a.drift.drift_pct
            << " %), from NMEA " << b.drift.final_drift_m << " m (" << b.drift.drift_pct << " %)\n";
}

}  // namespace
}  // namespace lidar_slam
