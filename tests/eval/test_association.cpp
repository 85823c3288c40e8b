#include "lidar_slam/eval/association.h"

#include <gtest/gtest.h>

#include "eval/synthetic.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {
namespace {

using testing::straight_drive;

TEST(Association, InterpolatesBetweenNeighbouringFixes) {
  // Reference at 1 Hz, trajectory at 10 Hz over the same 10 s.
  Trajectory ref_poses;
  for (int i = 0; i <= 10; ++i) {
    StampedPose sp;
    sp.stamp = i;
    sp.pose.translation() = Eigen::Vector3d(2.0 * i, 0, 0);
    ref_poses.push_back(sp);
  }
  const Trajectory traj = straight_drive(101, 0.0, 2.0);
  const Association a = associate(traj, pose_reference(ref_poses, "gt"), {0.0, 1.5});
  ASSERT_EQ(a.matched.size(), 101u);
  EXPECT_EQ(a.unmatched, 0u);
  EXPECT_NEAR(a.matched[37].reference.position.x(), 7.4, 1e-9);
}

TEST(Association, CountsUnmatchedFramesByReason) {
  // Reference covers 2.0 .. 8.0 s with a 1 s hole between 4.0 and 5.0 s.
  Trajectory ref_poses;
  for (int i = 20; i <= 80; ++i) {
    if (i > 40 && i < 50) continue;
    StampedPose sp;
    sp.stamp = 0.1 * i;
    ref_poses.push_back(sp);
  }
  const Trajectory traj = straight_drive(101);  // 0.0 .. 10.0 s
  const Association a = associate(traj, pose_reference(ref_poses, "gt"), {0.0, 0.5});
  EXPECT_EQ(a.reasons.at("before the reference starts"), 20u);        // 0.0 .. 1.9
  EXPECT_EQ(a.reasons.at("after the reference ends"), 20u);           // 8.1 .. 10.0
  EXPECT_EQ(a.reasons.at("reference gap wider than max_gap_s"), 9u);  // 4.1 .. 4.9
  EXPECT_EQ(a.unmatched, 49u);
  EXPECT_EQ(a.matched.size(), 52u);
}

TEST(Association, ClockOffsetShiftsTrajectoryTimes) {
  const Trajectory ref = straight_drive(50, 1000.0);
  const Trajectory traj = straight_drive(50, 0.0);
  EXPECT_TRUE(associate(traj, pose_reference(ref, "gt"), {}).matched.empty());
  const Association a = associate(traj, pose_reference(ref, "gt"), {1000.0, 0.5});
  EXPECT_EQ(a.matched.size(), 50u);
}

TEST(Association, NoMatchErrorPrintsBothTimeRangesAndAHint) {
  const Trajectory ref = straight_drive(50, 1317042272.0);  // epoch seconds (KITTI, 2011)
  const Trajectory traj = straight_drive(50, 0.0);          // plain seconds
  try {
    evaluate(traj, pose_reference(ref, "oxts"), {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no matching timestamps"), std::string::npos) << m;
    EXPECT_NE(m.find("0.000 .. 4.900"), std::string::npos) << m;
    EXPECT_NE(m.find("1317042272.000"), std::string::npos) << m;
    EXPECT_NE(m.find("Unix epoch"), std::string::npos) << m;
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
  }
}

TEST(Association, SlerpsOrientation) {
  ReferenceSample a, b;
  a.stamp = 0.0;
  b.stamp = 1.0;
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  const ReferenceSample m = interpolate(a, b, 0.25);
  EXPECT_NEAR(Eigen::AngleAxisd(m.orientation).angle(), 0.25, 1e-12);
}

}  // namespace
}  // namespace lidar_slam

namespace lidar_slam {
namespace {

TEST(RowStamps, AKittiPoseFileWithoutTimesIsPairedRowByRowAtTheTrajectorysRate) {
  // A 2 Hz drive: 10 Hz row stamps would pair frame k with pose 5k and report drift.
  Trajectory truth = testing::straight_drive(40);
  for (std::size_t i = 0; i < truth.size(); ++i) truth[i].stamp = 0.5 * static_cast<double>(i);
  Trajectory estimate = truth;
  for (auto& sp : estimate) sp.pose.translation() *= 1.05;  // 5 % too long
  Trajectory rows = truth;
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].stamp = 0.1 * static_cast<double>(i);
  Reference ref = pose_reference(rows, "poses.txt");
  ref.row_stamps = true;
  const EvalResult r = evaluate(estimate, ref, {});
  EXPECT_EQ(r.frames.size(), truth.size());
  EXPECT_NEAR(r.drift.drift_pct, 5.0, 1e-6);
  EXPECT_NE(r.reference_body_note.find("row by row"), std::string::npos) << r.reference_body_note;
  estimate.pop_back();
  try {
    evaluate(estimate, ref, {});
    FAIL() << "counts differ: must refuse";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--gt-times"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lidar_slam
