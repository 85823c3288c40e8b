#include "lidar_slam/eval/start_attitude.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "eval/synthetic.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {
namespace {

using testing::curved_drive;
using testing::drifting;
using testing::positions_of;
using testing::straight_drive;
using testing::transformed;

constexpr double kDeg = M_PI / 180.0;

/// The vehicle's attitude at the start in ENU: 8 deg roll, -6 deg pitch (nose down), 30 deg yaw.
Eigen::Isometry3d tilted_start() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_rpy(8.0 * kDeg, -6.0 * kDeg, 30.0 * kDeg);
  t.translation() = Eigen::Vector3d(500.0, -200.0, 40.0);
  return t;
}

/// The trajectory as SLAM reports it (its first pose is its world frame) and the reference's
/// ENU positions of the same drive started on a tilted vehicle.
struct Drive {
  Trajectory estimate;
  Reference reference;
};

Drive tilted(const Trajectory& level) {
  return {level, positions_of(transformed(level, tilted_start()))};
}

EvalSettings start_attitude_settings() {
  EvalSettings s;
  s.align = "auto";
  return s;
}

TEST(StartAttitude, RecoversEveryAngleOfATiltedStartOnACurvedDrive) {
  const Drive d = tilted(curved_drive(600));  // straight for 15 m, then a left turn
  const EvalResult r = evaluate(d.estimate, d.reference, start_attitude_settings());
  ASSERT_TRUE(r.start_attitude);
  const StartAttitude& a = *r.start_attitude;
  EXPECT_EQ(a.source, "estimated");
  EXPECT_NEAR(a.roll.deg, 8.0, 0.05);
  EXPECT_NEAR(a.pitch.deg, -6.0, 0.05);
  EXPECT_NEAR(a.yaw.deg, 30.0, 0.05);
  EXPECT_TRUE(a.unobservable.empty()) << a.detail;
  // The roll is the path's fused with the prior of a level vehicle (0 +- 10 deg), whose weight
  // against this exact path pulls it by about 1e-4 deg: 1 mm at the end.
  EXPECT_NEAR(r.drift.final_drift_m, 0.0, 0.005);
  EXPECT_NEAR(r.drift.vertical_drift_m, 0.0, 0.005);
}

TEST(StartAttitude, AStraightDriveFixesHeadingAndSlopeAndSaysRollIsUnobservable) {
  const Drive d = tilted(straight_drive(400));
  const EvalResult r = evaluate(d.estimate, d.reference, start_attitude_settings());
  ASSERT_TRUE(r.start_attitude);
  const StartAttitude& a = *r.start_attitude;
  EXPECT_NEAR(a.pitch.deg, -6.0, 0.05);
  EXPECT_NEAR(a.yaw.deg, 30.0, 0.05);
  EXPECT_EQ(a.unobservable, "roll");
  EXPECT_FALSE(a.roll.observable);
  EXPECT_NEAR(a.roll.deg, 0.0, 1e-6);        // the constraint
  EXPECT_NEAR(a.roll.sigma_deg, 10.0, 0.5);  // the bound
  // On a straight line the unknown roll moves nothing: the drift is still exact.
  EXPECT_NEAR(r.drift.final_drift_m, 0.0, 1e-6);
}

TEST(StartAttitude, TheOldYawOnlyFitTakesATiltedStartForDrift) {
  // What the start attitude fixes: first-metres fits yaw alone on the straight start.
  const Drive d = tilted(curved_drive(600, 100.0, 5.0, 5.0));
  EvalSettings s;
  s.align = "first-metres";
  EXPECT_GT(evaluate(d.estimate, d.reference, s).drift.vertical_drift_m, 5.0);
  EXPECT_LT(evaluate(d.estimate, d.reference, start_attitude_settings()).drift.final_drift_m,
            0.005);  // the level-vehicle prior's pull, as above
}

TEST(StartAttitude, AGivenAttitudeIsUsedAndAMissingYawIsFitted) {
  const Drive d = tilted(straight_drive(400));
  EvalSettings s = start_attitude_settings();
  s.given_attitude = parse_given_attitude("8,-6");
  const EvalResult r = evaluate(d.estimate, d.reference, s);
  ASSERT_TRUE(r.start_attitude);
  EXPECT_EQ(r.start_attitude->source, "given roll/pitch, estimated yaw");
  EXPECT_NEAR(r.start_attitude->roll.deg, 8.0, 1e-9);
  EXPECT_NEAR(r.start_attitude->yaw.deg, 30.0, 0.05);
  s.given_attitude = parse_given_attitude("8,-6,30");
  const EvalResult g = evaluate(d.estimate, d.reference, s);
  EXPECT_EQ(g.start_attitude->source, "given");
  EXPECT_NEAR(g.drift.final_drift_m, 0.0, 1e-6);
}

TEST(StartAttitude, MalformedOrMisplacedGivenAttitudeIsAUsageError) {
  EXPECT_THROW(parse_given_attitude("8"), Error);
  EXPECT_THROW(parse_given_attitude("8,x"), Error);
  EXPECT_THROW(parse_given_attitude("1,2,3,4"), Error);
  const Trajectory level = curved_drive(200);
  EvalSettings s = start_attitude_settings();
  s.given_attitude = parse_given_attitude("1,2");
  // An oriented reference carries its own attitude.
  EXPECT_THROW(evaluate(level, pose_reference(level, "gt.tum"), s), Error);
}

TEST(StartAttitude, AnOrientedReferenceGivesTheAttitudeItself) {
  const Trajectory truth = transformed(curved_drive(200), tilted_start());
  const EvalResult r = evaluate(curved_drive(200), pose_reference(truth, "gt.tum"), {});
  ASSERT_TRUE(r.start_attitude);
  EXPECT_EQ(r.start_attitude->source, "reference");
  EXPECT_NEAR(r.start_attitude->roll.deg, 8.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.drift_uncertainty.sigma_m, 0.0);  // exact reference
}

TEST(DriftUncertainty, PropagatedSigmaMatchesAMonteCarloOfReferenceNoise) {
  // A trajectory 1 % too long, scored against a reference with 2 cm / 4 cm noise: the spread
  // of the drift over many noisy logs must match the propagated 1-sigma.
  const Trajectory level = curved_drive(400);
  Trajectory estimate = level;
  for (auto& sp : estimate) sp.pose.translation() *= 1.01;
  const Reference clean = positions_of(transformed(level, tilted_start()));
  EvalSettings s = start_attitude_settings();
  s.start_attitude.estimate_error_fraction = 0.0;  // reference noise only
  s.start_attitude.attitude_error_deg_per_m = 0.0;
  s.start_attitude.heading_error_deg_per_m = 0.0;
  s.start_attitude.measure_error_fraction = false;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int trials = 150;
  double sum = 0.0, sum2 = 0.0, sigma = 0.0;
  for (int t = 0; t < trials; ++t) {
    Reference noisy = clean;
    for (auto& sample : noisy.samples) {
      sample.accuracy_m = 0.02;
      sample.position +=
          Eigen::Vector3d(0.02 * normal(rng), 0.02 * normal(rng), 0.04 * normal(rng));
    }
    const EvalResult r = evaluate(estimate, noisy, s);
    sum += r.drift.final_drift_m;
    sum2 += r.drift.final_drift_m * r.drift.final_drift_m;
    sigma += r.drift_uncertainty.sigma_m / trials;
  }
  const double mean = sum / trials;
  const double spread = std::sqrt(sum2 / trials - mean * mean);
  EXPECT_GT(spread, 0.0);
  EXPECT_GT(sigma / spread, 0.75) << "propagated " << sigma << " m, Monte-Carlo " << spread;
  EXPECT_LT(sigma / spread, 1.33) << "propagated " << sigma << " m, Monte-Carlo " << spread;
}

TEST(StartAttitude, TiltedStartsFrom0To12DegreesGiveTheExactDriftWithinItsUncertainty) {
  const Trajectory level = curved_drive(1400, 0.0, 5.0, 20.0, 0.05);
  const Trajectory estimate = drifting(level);
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const double tilt : {0.0, 4.0, 8.0, 12.0}) {
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = rotation_rpy(tilt * kDeg, -tilt * kDeg, 30.0 * kDeg);
    const Trajectory truth = transformed(level, start);
    const EvalResult exact = evaluate(estimate, pose_reference(truth, "gt.tum"), {});
    Reference rtk = positions_of(truth);  // RTK fixed: 1.5 cm horizontal, 3 cm vertical
    for (auto& sample : rtk.samples) {
      sample.accuracy_m = 0.015;
      sample.position +=
          Eigen::Vector3d(0.015 * normal(rng), 0.015 * normal(rng), 0.03 * normal(rng));
    }
    const EvalResult gps = evaluate(estimate, rtk, start_attitude_settings());
    SCOPED_TRACE("tilt " + std::to_string(tilt) + " deg: " + gps.start_attitude->detail);
    EXPECT_GT(exact.drift.drift_pct, 0.5);
    EXPECT_NEAR(gps.drift.drift_pct, exact.drift.drift_pct, 0.25);
    EXPECT_NEAR(gps.drift.vertical_drift_m, exact.drift.vertical_drift_m, 1.0);
    EXPECT_LE(std::abs(gps.drift.final_drift_m - exact.drift.final_drift_m),
              2.0 * gps.drift_uncertainty.sigma_m);
    EXPECT_NEAR(gps.start_attitude->roll.deg, tilt, 0.5);
    EXPECT_NEAR(gps.start_attitude->pitch.deg, -tilt, 0.5);
    EXPECT_LE(std::abs(gps.drift.vertical_drift_m - exact.drift.vertical_drift_m),
              2.0 * gps.drift_uncertainty.vertical_sigma_m);
  }
}

/// A drive as a poor SLAM reports it: heading and roll drifting by `yaw_rate` and `roll_rate`
/// rad per metre, climbing `climb` of its distance too much; its error past 100 m is metres.
Trajectory badly_drifting(const Trajectory& level, double yaw_rate, double roll_rate,
                          double climb) {
  Trajectory out = level;
  Eigen::Vector3d p = level.front().pose.translation();
  double s = 0.0;
  for (std::size_t k = 1; k < level.size(); ++k) {
    const Eigen::Vector3d step = level[k].pose.translation() - level[k - 1].pose.translation();
    s += step.norm();
    p += Eigen::AngleAxisd(yaw_rate * s, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(roll_rate * s, Eigen::Vector3d::UnitX()) * step +
         Eigen::Vector3d(0.0, 0.0, climb * step.norm());
    out[k].pose.translation() = p;
  }
  return out;
}

TEST(StartAttitude, ARollTheLogCannotFixShowsAsAWideVerticalUncertainty) {
  // The first turn after 100 m, where this trajectory is already metres off: the roll fit
  // cannot tell that error from a rotation. The error rate the first alignment measures (4.3 %)
  // must set the stated sigmas, and they must cover what the exact poses say. (On the full
  // offroad_atv trail the a priori 1 % did not: tests/regression/gps_acceptance.sh.)
  const Trajectory level = curved_drive(1400, 0.0, 5.0, 20.0, 0.05);
  const Trajectory estimate = badly_drifting(level, 4e-4, 4e-4, 0.01);
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.linear() = rotation_rpy(8.0 * kDeg, -6.0 * kDeg, 30.0 * kDeg);
  const Trajectory truth = transformed(level, start);
  const EvalResult exact = evaluate(estimate, pose_reference(truth, "gt.tum"), {});
  const Reference rtk = positions_of(truth);
  EvalSettings measured = start_attitude_settings(), prior = measured;
  prior.start_attitude.measure_error_fraction = false;
  const EvalResult gps = evaluate(estimate, rtk, measured);
  const EvalResult old = evaluate(estimate, rtk, prior);
  const double miss = std::abs(gps.drift.vertical_drift_m - exact.drift.vertical_drift_m);
  SCOPED_TRACE(gps.start_attitude->detail);
  EXPECT_NEAR(gps.start_attitude->error_fraction, 0.043, 0.005);
  EXPECT_DOUBLE_EQ(old.start_attitude->error_fraction, 0.01);
  EXPECT_LE(miss, gps.drift_uncertainty.vertical_sigma_m);
  EXPECT_GT(gps.drift_uncertainty.vertical_sigma_m, 2.0 * old.drift_uncertainty.vertical_sigma_m);
  EXPECT_LE(std::abs(gps.drift.final_drift_m - exact.drift.final_drift_m),
            gps.drift_uncertainty.sigma_m);
  std::printf("vertical: exact %.2f m, measured %.2f +- %.2f m, a priori %.2f +- %.2f m\n",
              exact.drift.vertical_drift_m, gps.drift.vertical_drift_m,
              gps.drift_uncertainty.vertical_sigma_m, old.drift.vertical_drift_m,
              old.drift_uncertainty.vertical_sigma_m);
}

}  // namespace
}  // namespace lidar_slam
