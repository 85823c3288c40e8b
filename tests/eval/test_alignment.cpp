#include "lidar_slam/eval/alignment.h"

#include <gtest/gtest.h>

#include "eval/synthetic.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {
namespace {

using testing::curved_drive;
using testing::some_transform;
using testing::straight_drive;
using testing::transformed;

std::vector<Eigen::Vector3d> positions(const Trajectory& t) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& sp : t) out.push_back(sp.pose.translation());
  return out;
}

TEST(Alignment, AutoPicksOriginWhenTheReferenceHasOrientation) {
  EXPECT_EQ(parse_align_mode("auto", true), AlignMode::kOrigin);
  EXPECT_EQ(parse_align_mode("auto", false), AlignMode::kStartAttitude);
  EXPECT_EQ(parse_align_mode("sim3", true), AlignMode::kSim3);
  EXPECT_THROW(parse_align_mode("best", true), Error);
}

TEST(Alignment, UmeyamaRecoversTheTransformOfACopy) {
  const Trajectory est = curved_drive(150);
  const Eigen::Isometry3d t = some_transform();
  const Alignment a = align_umeyama(positions(est), positions(transformed(est, t)), false);
  EXPECT_TRUE(a.rotation.isApprox(t.rotation(), 1e-9));
  EXPECT_TRUE(a.translation.isApprox(t.translation(), 1e-9));
  EXPECT_DOUBLE_EQ(a.scale, 1.0);
}

TEST(Alignment, Sim3RecoversScale) {
  const Trajectory ref = curved_drive(150);
  std::vector<Eigen::Vector3d> est = positions(ref);
  for (auto& p : est) p *= 0.8;
  const Alignment a = align_umeyama(est, positions(ref), true);
  EXPECT_NEAR(a.scale, 1.25, 1e-9);
  EXPECT_TRUE(a.apply(est.back()).isApprox(positions(ref).back(), 1e-9));
}

TEST(Alignment, FirstMetresOnAStraightStartFitsYawOnly) {
  // The first 10 m are straight: SE(3) would be free to roll about the path.
  const Trajectory ref = curved_drive(150, 0.0, 5.0, 5.0);
  const Eigen::Isometry3d yaw_only(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d t = yaw_only;
  t.translation() = Eigen::Vector3d(3, 4, 5);
  const Alignment a =
      align_first_metres(positions(transformed(ref, t.inverse())), positions(ref), {});
  EXPECT_NE(a.detail.find("yaw + translation"), std::string::npos) << a.detail;
  EXPECT_TRUE(a.rotation.isApprox(t.rotation(), 1e-6));
  EXPECT_TRUE(a.translation.isApprox(t.translation(), 1e-6));
  EXPECT_GT(a.frames_used, 10u);
  EXPECT_LT(a.frames_used, 30u);  // 10 m at 0.5 m per frame
}

TEST(Alignment, FirstMetresOnACurvedStartFitsSe3) {
  const Trajectory ref = curved_drive(150, 0.0, 5.0, 0.0, 0.6);
  const Eigen::Isometry3d t = some_transform();
  const Alignment a = align_first_metres(positions(ref), positions(transformed(ref, t)), {});
  EXPECT_NE(a.detail.find("SE(3)"), std::string::npos) << a.detail;
  EXPECT_TRUE(a.rotation.isApprox(t.rotation(), 1e-6));
}

TEST(Alignment, FirstMetresWhileStandingStillIsTranslationOnly) {
  std::vector<Eigen::Vector3d> est(5, Eigen::Vector3d(1, 1, 1));
  std::vector<Eigen::Vector3d> ref(5, Eigen::Vector3d(4, 5, 6));
  const Alignment a = align_first_metres(est, ref, {});
  EXPECT_TRUE(a.rotation.isIdentity());
  EXPECT_TRUE(a.apply(est[0]).isApprox(ref[0]));
}

TEST(Alignment, OriginPutsTheFirstPoseOntoTheReference) {
  const Trajectory est = curved_drive(50);
  const Eigen::Isometry3d t = some_transform();
  const Trajectory ref = transformed(est, t);
  const Alignment a = align_origin(est.front().pose, ref.front().pose);
  EXPECT_TRUE(a.apply(est.back().pose).isApprox(ref.back().pose, 1e-9));
}

// The headline property: every mode gives zero error on a rotated, translated copy.
TEST(Alignment, EveryModeGivesZeroErrorOnARigidCopy) {
  // Curved from the start, so first-metres fits SE(3) (a straight start only fixes yaw).
  const Trajectory est = curved_drive(200, 100.0, 5.0, 0.0, 0.4);
  const Trajectory ref_poses = transformed(est, some_transform());
  for (const char* mode : {"origin", "first-metres", "se3", "sim3"}) {
    EvalSettings s;
    s.align = mode;
    const EvalResult r = evaluate(est, pose_reference(ref_poses, "gt.tum"), s);
    EXPECT_NEAR(r.drift.final_drift_m, 0.0, 1e-6) << mode;
    EXPECT_NEAR(r.ate.max_m, 0.0, 1e-6) << mode;
    EXPECT_NEAR(r.rpe.rmse_m, 0.0, 1e-6) << mode;
    EXPECT_STREQ(align_mode_name(r.alignment.mode), mode);
  }
}

TEST(Alignment, OriginNeedsOrientation) {
  const Trajectory est = straight_drive(30);
  EvalSettings s;
  s.align = "origin";
  EXPECT_THROW(evaluate(est, testing::positions_of(est), s), Error);
}

}  // namespace
}  // namespace lidar_slam
