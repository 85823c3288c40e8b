// Known answers for the route, the ground and the solids.
#include <gtest/gtest.h>

#include <cmath>

#include "lidar_slam/io/labels.h"
#include "lidar_slam/sim/ego_motion.h"
#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/primitives.h"
#include "lidar_slam/sim/random.h"
#include "lidar_slam/sim/sensor_model.h"
#include "lidar_slam/sim/terrain.h"

namespace lidar_slam::sim {
namespace {

PathSpec l_path(double radius) {
  PathSpec spec;
  spec.speed = 2.0;
  spec.turn_radius = radius;
  spec.waypoints = {{0.0, 0.0, -1.0}, {20.0, 0.0, -1.0}, {20.0, 10.0, -1.0}};
  return spec;
}

TEST(Path, SharpCornersGoThroughTheWaypoints) {
  const Path path(l_path(0.0));
  EXPECT_NEAR(path.length(), 30.0, 1e-12);
  EXPECT_NEAR(path.duration(), 15.0, 1e-6);
  EXPECT_TRUE(path.at(path.waypoint_distance(1)).xy.isApprox(Eigen::Vector2d(20.0, 0.0)));
  EXPECT_TRUE(path.at(30.0).xy.isApprox(Eigen::Vector2d(20.0, 10.0)));
  EXPECT_NEAR(path.at(25.0).heading, M_PI / 2, 1e-12);
}

TEST(Path, TurnReplacesTheCornerByAnArc) {
  const double r = 4.0;
  const Path path(l_path(r));
  // A 90-degree turn cuts 2r of straight and adds a quarter circle.
  EXPECT_NEAR(path.length(), 30.0 - 2 * r + M_PI * r / 2, 1e-9);
  // Mid-turn the route is r (sqrt 2 - 1) from the corner, heading 45 degrees.
  const PathPoint mid = path.at(path.waypoint_distance(1));
  EXPECT_NEAR((mid.xy - Eigen::Vector2d(20.0, 0.0)).norm(), r * (std::sqrt(2.0) - 1.0), 1e-9);
  EXPECT_NEAR(mid.heading, M_PI / 4, 1e-9);
  // The route is continuous across the ends of the turn.
  for (double s : {20.0 - r, 20.0 - r + M_PI * r / 2}) {
    EXPECT_LT((path.at(s - 1e-6).xy - path.at(s + 1e-6).xy).norm(), 1e-5);
  }
  EXPECT_NEAR(path.distance_to({20.0, 5.0}), 0.0, 1e-9);
  EXPECT_NEAR(path.distance_to({10.0, 3.0}), 3.0, 1e-9);
  EXPECT_NEAR(path.distance_to({20.0, 0.0}), r * (std::sqrt(2.0) - 1.0), 1e-9);
}

TEST(Path, SpeedProfileSetsTheTiming) {
  PathSpec spec;
  spec.turn_radius = 0.0;
  // 1 m/s rising linearly to 3 m/s over 20 m: ds/dt = 1 + s/10, so t(20) = 10 ln 3.
  spec.waypoints = {{0.0, 0.0, 1.0}, {20.0, 0.0, 3.0}};
  const Path path(spec);
  EXPECT_NEAR(path.duration(), 10.0 * std::log(3.0), 1e-4);
  EXPECT_NEAR(path.distance_at(5.0), 10.0 * (std::exp(0.5) - 1.0), 1e-4);
}

TEST(Terrain, HeightIsTheGriddedProceduralHeight) {
  TerrainSpec spec;
  spec.cell = 0.5;
  spec.slopes = {{0.0, 5.0, 10.0, 0.2}};
  const Path path(l_path(0.0));
  const Terrain terrain(spec, path, 20.0);
  // A ramp is linear, so the bilinear grid reproduces it away from its two knees.
  EXPECT_NEAR(terrain.height(-3.0, 2.0), 0.0, 1e-6);
  EXPECT_NEAR(terrain.height(8.25, 1.0), 0.2 * 3.25, 1e-6);
  EXPECT_NEAR(terrain.height(30.0, 1.0), 2.0, 1e-6);
  EXPECT_NEAR(terrain.max_gradient(), 0.2, 1e-6);
}

TEST(Terrain, RayHitsLieOnTheGround) {
  TerrainSpec spec;
  spec.waves = {{0.5, 12.0, 30.0, 0.0}, {0.2, 5.0, 100.0, 40.0}};
  const Path path(l_path(3.0));
  const Terrain terrain(spec, path, 30.0);
  Rng rng(5);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d origin(rng.uniform(0.0, 20.0), rng.uniform(0.0, 10.0), 2.0);
    const double el = rng.uniform(-0.5, -0.02), az = rng.uniform(-M_PI, M_PI);
    const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
    const double t = terrain.intersect(origin, dir, 100.0);
    if (t < 0.0) continue;
    ++hits;
    const Eigen::Vector3d p = origin + t * dir;
    ASSERT_NEAR(p.z(), terrain.height(p.x(), p.y()), 1e-5);
    // Nothing earlier on the ray is below ground (checked on a fine sampling).
    for (double u = 0.0; u < t - 0.01; u += 0.01) {
      const Eigen::Vector3d q = origin + u * dir;
      ASSERT_GT(q.z(), terrain.height(q.x(), q.y()) - 1e-9) << "ray passed under the ground";
    }
  }
  EXPECT_GT(hits, 1500);
}

TEST(Terrain, RoadAndSidewalkFollowThePath) {
  TerrainSpec spec;
  spec.road_width = 6.0;
  spec.sidewalk_width = 2.0;
  const Path path(l_path(0.0));
  const Terrain terrain(spec, path, 10.0);
  EXPECT_EQ(terrain.label(10.0, 0.0), label_id::kRoad);
  EXPECT_EQ(terrain.label(10.0, 2.5), label_id::kRoad);
  EXPECT_EQ(terrain.label(10.0, -4.0), label_id::kSidewalk);
  EXPECT_EQ(terrain.label(10.0, 7.0), label_id::kTerrain);
  EXPECT_EQ(terrain.label(24.0, 5.0), label_id::kSidewalk);
}

TEST(Primitives, KnownIntersections) {
  const Eigen::Vector3d o(0.0, 0.0, 1.0), x(1.0, 0.0, 0.0);
  EXPECT_NEAR(intersect(make_sphere({10.0, 0.0, 1.0}, 2.0, 1), o, x, 100.0), 8.0, 1e-12);
  EXPECT_LT(intersect(make_sphere({10.0, 3.0, 1.0}, 2.0, 1), o, x, 100.0), 0.0);
  EXPECT_LT(intersect(make_sphere({10.0, 0.0, 1.0}, 2.0, 1), o, x, 5.0), 0.0) << "beyond t_max";
  EXPECT_NEAR(intersect(make_cylinder(5.0, 0.0, 0.0, 3.0, 0.5, 1), o, x, 100.0), 4.5, 1e-12);
  EXPECT_LT(intersect(make_cylinder(5.0, 0.0, 2.0, 3.0, 0.5, 1), o, x, 100.0), 0.0);
  // Looking straight down onto the top cap.
  EXPECT_NEAR(
      intersect(make_cylinder(0.0, 0.0, -3.0, 0.5, 0.5, 1), o, -Eigen::Vector3d::UnitZ(), 100.0),
      0.5, 1e-12);
  // A box turned by 45 degrees shows its corner: 10 - sqrt(2) * 1.
  const Primitive box = make_box(10.0, 0.0, 0.0, {2.0, 2.0, 4.0}, M_PI / 4, 1);
  EXPECT_NEAR(intersect(box, o, x, 100.0), 10.0 - std::sqrt(2.0), 1e-12);
  // From inside a box the ray meets the far wall.
  const Primitive room = make_box(0.0, 0.0, 0.0, {10.0, 4.0, 3.0}, 0.0, 1);
  EXPECT_NEAR(intersect(room, o, x, 100.0), 5.0, 1e-12);
  EXPECT_GE(box.bound_radius, std::sqrt(1.0 + 1.0 + 4.0) - 1e-12);
}

TEST(SensorModel, BeamTables) {
  const SensorModel vlp = make_sensor_model("vlp16");
  ASSERT_EQ(vlp.rows(), 16);
  EXPECT_DOUBLE_EQ(vlp.elevations_deg.front(), -15.0);
  EXPECT_NEAR(vlp.elevations_deg[8], 1.0, 1e-12);
  const SensorModel hdl32 = make_sensor_model("hdl32e");
  ASSERT_EQ(hdl32.rows(), 32);
  EXPECT_NEAR(hdl32.elevations_deg.back(), 10.67, 1e-12);
  EXPECT_EQ(hdl32.ground_scan_index, 20);
  const SensorModel hdl64 = make_sensor_model("hdl64e", 2000);
  ASSERT_EQ(hdl64.rows(), 64);
  EXPECT_EQ(hdl64.columns, 2000);
  EXPECT_NEAR(hdl64.elevations_deg[0], -24.33, 1e-12);
  EXPECT_NEAR(hdl64.elevations_deg[31], -8.83, 1e-12);
  EXPECT_NEAR(hdl64.elevations_deg[32], -8.33, 1e-12);
  EXPECT_NEAR(hdl64.elevations_deg[63], 2.0, 1e-12);
  EXPECT_NEAR(hdl64.elevations_deg[33] - hdl64.elevations_deg[32], 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(hdl64.elevations_deg[1] - hdl64.elevations_deg[0], 0.5, 1e-12);
  for (int i = 1; i < 64; ++i) EXPECT_GT(hdl64.elevations_deg[i], hdl64.elevations_deg[i - 1]);
}

TEST(Random, SameSeedSameDrawsAndNormalMoments) {
  Rng a(42), b(42), c(43);
  double sum = 0.0, sq = 0.0;
  bool differs = false;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal());
    differs = differs || x != c.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
  EXPECT_NE(mix_seed(1, 0), mix_seed(1, 1));
}

TEST(EgoMotion, BodyFollowsTheSlope) {
  TerrainSpec spec;
  spec.slopes = {{0.0, -100.0, 200.0, 0.1}};  // 10 % uphill towards east everywhere here
  PathSpec p = l_path(0.0);
  const Path path(p);
  const Terrain terrain(spec, path, 20.0);
  VehicleSpec vehicle;
  const EgoMotion motion(path, terrain, vehicle);
  const Eigen::Isometry3d pose = motion.vehicle_pose(2.5);  // 5 m along the first leg
  EXPECT_NEAR(pose.translation().x(), 5.0, 1e-6);
  EXPECT_NEAR(pose.translation().z(), terrain.height(5.0, 0.0), 1e-6);
  const Eigen::Vector3d forward = pose.linear().col(0);
  EXPECT_NEAR(std::atan2(forward.z(), forward.x()), std::atan(0.1), 1e-6);
  EXPECT_NEAR(pose.linear().col(1).z(), 0.0, 1e-9) << "no roll across a ramp along x";
}

}  // namespace
}  // namespace lidar_slam::sim
