// The run status of issue 19 extended by issue 24: degeneracy that persists and scans mostly
// dropped as moving make a run degraded; the occasional one does not.
#include <gtest/gtest.h>

#include "lidar_slam/backend/track_health.h"

namespace lidar_slam {
namespace {

/// `frames` frames driving 0.5 m a frame at 10 Hz; `mark(i, e)` sets what frame i had.
template <class Mark>
TrackHealth drive(int frames, Mark mark) {
  TrackHealth h;
  for (int i = 0; i < frames; ++i) {
    FrameEstimate e;
    e.pose.translation().x() = 0.5 * i;
    e.mapped = true;
    e.mapping.updated = true;
    mark(i, e);
    h.add(static_cast<std::size_t>(i), 0.1 * i, e);
  }
  return h;
}

// The dense-traffic drive of issue 24: 77 of 78 frames degenerate, exit 0, status ok.
TEST(TrackHealth, DegenerateOnNearlyEveryFrameIsDegraded) {
  const TrackHealth h = drive(78, [](int i, FrameEstimate& e) { e.degenerate = i > 0; });
  EXPECT_EQ(h.count(FrameCause::kDegenerate), 77U);
  EXPECT_EQ(h.status(), "degraded");
}

// The offroad trail drifts 0.456 % with 55 % of its frames degenerate, 27 % in the map.
TEST(TrackHealth, OdometryDegenerateOnMostFramesStaysOk) {
  const TrackHealth h = drive(100, [](int i, FrameEstimate& e) {
    e.degenerate = i % 20 < 11;
    e.mapping.weak_directions = i % 20 < 5 ? 1 : 0;
  });
  EXPECT_EQ(h.count(FrameCause::kMapDegenerate), 25U);
  EXPECT_EQ(h.status(), "ok");
}

// A truck alongside on the highway: 70 % of the map solves degenerate, 70 % drift.
TEST(TrackHealth, MapDegenerateOnMostFramesIsDegraded) {
  const TrackHealth h = drive(100, [](int i, FrameEstimate& e) {
    e.mapping.weak_directions = i % 10 < 7 ? 1 : 0;
    e.degenerate = e.mapping.weak_directions > 0;
  });
  EXPECT_EQ(h.count(FrameCause::kMapDegenerate), 70U);
  EXPECT_EQ(h.status(), "degraded");
}

TEST(TrackHealth, OccasionalDegenerateFramesStayOk) {
  // The demo drives 0.056 % with 11 % of its frames degenerate.
  const TrackHealth h = drive(78, [](int i, FrameEstimate& e) { e.degenerate = i % 9 == 0; });
  EXPECT_EQ(h.count(FrameCause::kDegenerate), 9U);
  EXPECT_EQ(h.status(), "ok");
}

TEST(TrackHealth, ScansMostlyDroppedAsMovingAreDegraded) {
  const TrackHealth h =
      drive(78, [](int i, FrameEstimate& e) { e.moving_share = i >= 60 ? 0.8 : 0.1; });
  EXPECT_EQ(h.count(FrameCause::kMostlyMoving), 18U);
  EXPECT_EQ(h.degraded_frames(), 18U);
  EXPECT_EQ(h.status(), "degraded");
}

TEST(TrackHealth, AMinorityDroppedAsMovingStaysOk) {
  const TrackHealth h = drive(78, [](int, FrameEstimate& e) { e.moving_share = 0.4; });
  EXPECT_EQ(h.count(FrameCause::kMostlyMoving), 0U);
  EXPECT_EQ(h.status(), "ok");
}

}  // namespace
}  // namespace lidar_slam
