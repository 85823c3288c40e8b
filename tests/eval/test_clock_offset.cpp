#include "lidar_slam/eval/clock_offset.h"

#include <gtest/gtest.h>

#include "eval/synthetic.h"

namespace lidar_slam {
namespace {

TEST(ClockOffset, RecoversAKnownOffset) {
  // The reference clock runs 0.237 s ahead of the trajectory's: the same motion is stamped
  // later in the reference. Curved, with changing speed, so the offset is observable.
  const Trajectory truth = testing::curved_drive(200, 50.0, 5.0, 2.0, 0.3);
  Trajectory ref = truth;
  for (auto& sp : ref) sp.stamp += 0.237;
  EvalSettings s;
  const ClockOffsetEstimate e =
      estimate_clock_offset(truth, pose_reference(ref, "gt"), s, {0.5, 0.02});
  EXPECT_NEAR(e.offset_s, 0.237, 2e-3);
  EXPECT_LT(e.ate_rmse_m, 0.01);
  EXPECT_GT(e.evaluations, 50u);
}

}  // namespace
}  // namespace lidar_slam
