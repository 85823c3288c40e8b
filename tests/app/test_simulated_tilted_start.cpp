// Issue 17's family of tilted starts on the simulator's own ground: offroad_atv's trail with a
// ramp under its start (terrain.slopes) that tilts the vehicle by 0, 4, 8 and 12 deg in roll
// and in pitch, its vehicle model on that ground giving the exact poses, and its RTK receiver
// model (fixed, float and lost stretches) giving the log. No LiDAR is rendered: the estimate is
// the exact path with a known drift (heading and climb), so the exact drift is known too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "eval/synthetic.h"
#include "lidar_slam/eval/evaluate.h"
#include "lidar_slam/eval/start_attitude.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/simulation.h"

namespace lidar_slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// offroad_atv with its swells and ramp replaced by one ramp under the start: rising at 45 deg
/// to the left of the first leg, so the vehicle starts nose up by `tilt` and rolled by
/// atan(sin(tilt)) (11.7 deg at 12), until it leaves the ramp 40 m along its direction.
sim::Scenario tilted_trail(double tilt_deg) {
  sim::Scenario s = sim::load_scenario(std::string(LIDAR_SLAM_SOURCE_DIR) +
                                       "/data_samples/scenarios/offroad_atv.yaml");
  const auto& w = s.path.waypoints;
  const double heading = std::atan2(w[1].y - w[0].y, w[1].x - w[0].x) / kDeg;
  s.terrain.waves.clear();
  sim::SlopeSpec ramp;
  ramp.direction_deg = heading + 45.0;
  ramp.start = -40.0;
  ramp.length = 80.0;
  ramp.gradient = std::sqrt(2.0) * std::tan(tilt_deg * kDeg);
  s.terrain.slopes = {ramp};
  return s;
}

TEST(SimulatedTiltedStart, From0To12DegreesTheGpsDriftIsTheExactOneWithinItsUncertainty) {
  const int frames = 600;  // 60 s, 340 m: through the first turn at 120 m and the second
  for (const double tilt : {0.0, 4.0, 8.0, 12.0}) {
    const sim::Simulation sim(tilted_trail(tilt));
    const Trajectory truth = sim.ground_truth(frames);
    const Eigen::Vector3d rpy = euler_rpy(truth.front().pose.rotation()) / kDeg;
    SCOPED_TRACE("tilt " + std::to_string(tilt) + " deg: start roll " + std::to_string(rpy.x()) +
                 ", pitch " + std::to_string(rpy.y()));
    ASSERT_NEAR(rpy.y(), -tilt, 0.05);  // nose up
    ASSERT_NEAR(rpy.x(), std::atan(std::sin(tilt * kDeg)) / kDeg, 0.05);
    // SLAM's frame is its first vehicle frame.
    Trajectory level = truth;
    const Eigen::Isometry3d first_inv = truth.front().pose.inverse();
    for (auto& p : level) p.pose = first_inv * p.pose;
    const Trajectory estimate = testing::drifting(level);

    GpsLog log;
    log.path = "simulated.nmea";
    log.format = "nmea";
    for (const GpsFix& f : sim.gps(frames, 31)) {
      if (f.fix != FixQuality::kNone) log.fixes.push_back(f);  // as a reader drops them
    }
    EvalSettings settings;
    const LeverArmOptions& arm = sim.scenario().sensor.lever_arm;
    settings.antenna_in_body = Eigen::Vector3d(arm.x, arm.y, arm.z);
    const EvalResult exact = evaluate(estimate, pose_reference(truth, "poses.tum"), {});
    const EvalResult gps = evaluate(estimate, position_reference(log), settings);
    ASSERT_TRUE(gps.start_attitude.has_value());
    SCOPED_TRACE(gps.start_attitude->detail);
    std::printf(
        "tilt %4.1f: drift %.3f %% (exact %.3f) +- %.3f, vertical %.2f m (exact %.2f) +- %.2f, "
        "roll %.2f +- %.2f (%.2f), pitch %.2f (%.2f), rate %.3f\n",
        tilt, gps.drift.drift_pct, exact.drift.drift_pct, gps.drift_uncertainty.sigma_pct,
        gps.drift.vertical_drift_m, exact.drift.vertical_drift_m,
        gps.drift_uncertainty.vertical_sigma_m, gps.start_attitude->roll.deg,
        gps.start_attitude->roll.sigma_deg, rpy.x(), gps.start_attitude->pitch.deg, rpy.y(),
        gps.start_attitude->error_fraction);
    EXPECT_GT(exact.drift.drift_pct, 0.5);
    EXPECT_NEAR(gps.drift.drift_pct, exact.drift.drift_pct, 0.25);
    EXPECT_LE(std::abs(gps.drift.drift_pct - exact.drift.drift_pct),
              gps.drift_uncertainty.sigma_pct);
    // The roll about the first leg is fitted on the segments through the turns past 120 m:
    // 0.03 / 0.19 / 0.36 / 0.67 deg wrong at 0 / 4 / 8 / 12 deg, which moves the end by up to
    // 1.8 m vertically (0.9 m at 8 deg). The vertical drift must be within 1 m or carry a
    // 1-sigma that says so (1.30-2.07 m here).
    const double miss = std::abs(gps.drift.vertical_drift_m - exact.drift.vertical_drift_m);
    EXPECT_LE(miss, std::max(1.0, gps.drift_uncertainty.vertical_sigma_m));
    EXPECT_NEAR(gps.start_attitude->pitch.deg, rpy.y(), 0.5);
    EXPECT_LE(std::abs(gps.start_attitude->roll.deg - rpy.x()), gps.start_attitude->roll.sigma_deg);
  }
}

}  // namespace
}  // namespace lidar_slam
