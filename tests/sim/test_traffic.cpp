// Road users: moving bodies placed at each firing's own time, their labels, the traffic
// switch, and scenario errors for them.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/labels.h"
#include "lidar_slam/sim/simulation.h"
#include "sim_test_util.h"

namespace lidar_slam::sim {
namespace {

// The ego stands still (a 100 s wait at its first waypoint) with a noiseless VLP-16 1 m up;
// a car drives east at 20 m/s along y = -8 and is at x = 0 at t = 1 s.
const char* kPassingCar =
    "sensor: {model: vlp16, noise_sigma: 0.0, dropout: 0.0, min_range: 0.5, max_range: 60.0,\n"
    "         mount: {z: 1.0}}\n"
    "path:\n"
    "  waypoints: [{x: 0.0, y: 0.0, wait: 100.0}, {x: 1.0, y: 0.0}]\n"
    "objects:\n"
    "  road_users:\n"
    "    - kind: car\n"
    "      path: {speed: 20.0, waypoints: [{x: -20.0, y: -8.0}, {x: 60.0, y: -8.0}]}\n";

Eigen::Vector3d world_point(const Simulation& sim, int k, const Point& p) {
  const Eigen::Isometry3d sensor = sim.motion().vehicle_pose(sim.frame_time(k)) * sim.mount();
  return sensor * Eigen::Vector3d(p.x, p.y, p.z);
}

/// Is a body-frame point within `grow` metres of the inside of a (yaw-free) part?
bool inside(const Primitive& part, const Eigen::Vector3d& q, double grow) {
  const Eigen::Vector3d d = q - part.center;
  switch (part.shape) {
    case Shape::kSphere:
      return d.norm() <= part.half.x() + grow;
    case Shape::kCylinder:
      return std::hypot(d.x(), d.y()) <= part.half.x() + grow &&
             std::abs(d.z()) <= part.half.z() + grow;
    case Shape::kBox:
      break;
  }
  return (d.cwiseAbs() - part.half).maxCoeff() <= grow;
}

bool inside_body(const RoadUser& user, const Eigen::Vector3d& body_point, double grow) {
  for (const Primitive& part : user.parts()) {
    if (inside(part, body_point, grow)) return true;
  }
  return false;
}

TEST(Traffic, MovingCarPointsAreWhereItsPathSaysAtTheirOwnTime) {
  const Simulation sim(parse_scenario(kPassingCar, "passing.yaml"));
  const int k = 10;  // t0 = 1.0 s: the car's centre is at x = 0 when the sweep starts
  const LidarFrame frame = sim.frame(k, 1);
  std::size_t car = 0, beyond_start_pose = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    if ((frame.labels[i] & 0xFFFFU) != label_id::kMovingCar) continue;
    ++car;
    EXPECT_EQ(frame.labels[i] >> 16, 1U) << "instance id = index + 1";
    const Eigen::Vector3d w = world_point(sim, k, frame.points[i]);
    // Known answer: the body spans centre +- 2.2 m along x, 1.8 m wide, 1.6 m high.
    const double centre = -20.0 + 20.0 * (sim.frame_time(k) + frame.points[i].time);
    EXPECT_LE(std::abs(w.x() - centre), 2.2 + 1e-3) << "point " << i;
    EXPECT_GE(w.y(), -8.9 - 1e-3);
    EXPECT_LE(w.y(), -7.1 + 1e-3);
    EXPECT_LE(w.z(), 1.6 + 1e-3);
    // At the sweep's start the car was up to 1.5 m further back.
    if (w.x() > 2.2 + 0.5) ++beyond_start_pose;
  }
  EXPECT_GT(car, 200U);
  EXPECT_GT(beyond_start_pose, 50U) << "points must follow the car during the sweep";
}

TEST(Traffic, LabelsMatchTheGeometryOfEveryRoadUser) {
  Scenario scenario = test::load_sample("urban_traffic_vlp16");
  scenario.sensor.noise_sigma = 0.0;
  scenario.sensor.dropout = 0.0;
  const Simulation sim(scenario);
  const auto& users = sim.world().road_users;
  ASSERT_EQ(users.size(), scenario.objects.road_users.size());
  std::map<std::uint32_t, std::size_t> classes;
  // Driving (the cyclist behind), and waiting at the light while the truck crosses.
  for (int k : {10, 110}) {
    const LidarFrame frame = sim.frame(k, 1);
    const Eigen::Isometry3d sensor = sim.motion().vehicle_pose(sim.frame_time(k)) * sim.mount();
    std::vector<Placement> placed(users.size());
    float placed_time = -1.0F;
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      const double t = sim.frame_time(k) + frame.points[i].time;
      if (frame.points[i].time != placed_time) {  // points come column by column
        placed_time = frame.points[i].time;
        for (std::size_t u = 0; u < users.size(); ++u) {
          placed[u] = users[u].place(t, sim.world().terrain);
        }
      }
      const Point& p = frame.points[i];
      const Eigen::Vector3d w = sensor * Eigen::Vector3d(p.x, p.y, p.z);
      const std::uint32_t instance = frame.labels[i] >> 16;
      for (std::size_t u = 0; u < users.size(); ++u) {
        const Eigen::Vector3d q = placed[u].to_body(w);
        if (instance == u + 1) {
          ASSERT_TRUE(inside_body(users[u], q, 2e-3)) << "frame " << k << " point " << i;
          ASSERT_EQ(frame.labels[i], users[u].label_at(t));
        } else {
          ASSERT_FALSE(inside_body(users[u], q, -2e-3)) << "frame " << k << " point " << i;
        }
      }
      if (instance > 0) ++classes[frame.labels[i] & 0xFFFFU];
    }
  }
  for (std::uint32_t c :
       {label_id::kCar, label_id::kTruck, label_id::kMovingCar, label_id::kMovingTruck,
        label_id::kMovingBicyclist, label_id::kMovingPerson}) {
    EXPECT_GT(classes[c], 20U) << "class " << c;
  }
}

TEST(Traffic, QueuedCarIsStaticWhileItWaitsAndMovingOtherwise) {
  const Simulation sim(test::load_sample("urban_traffic_vlp16"));
  // Road user 9 (instance 10) queues ahead of the ego: moving at 1 s, waiting at 12 s.
  const RoadUser& queued = sim.world().road_users[9];
  EXPECT_EQ(queued.label_at(1.0), label_id::kMovingCar | (10U << 16));
  EXPECT_EQ(queued.label_at(12.0), label_id::kCar | (10U << 16));
  EXPECT_EQ(queued.label_at(22.0), label_id::kMovingCar | (10U << 16));
  EXPECT_EQ(sim.world().road_users[0].label_at(5.0), label_id::kCar | (1U << 16)) << "parked";
}

/// (ring, column) of each point of a sweep.
std::map<std::pair<int, long>, std::size_t> by_ray(const Simulation& sim, const LidarFrame& f) {
  std::map<std::pair<int, long>, std::size_t> out;
  const double per_column = sim.sensor().scan_period / sim.sensor().columns;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    out[{f.points[i].ring, std::lround(f.points[i].time / per_column)}] = i;
  }
  return out;
}

TEST(Traffic, SwitchRemovesExactlyTheMovingRoadUsersPoints) {
  Scenario with = test::load_sample("urban_traffic_vlp16");
  with.sensor.noise_sigma = 0.0;
  with.sensor.dropout = 0.0;
  with.sensor.foliage_depth = 0.0;  // all three draw from the frame's stream in firing order
  Scenario without = with;
  without.traffic = false;
  const Simulation a(with), b(without);
  std::set<std::uint32_t> movers;
  for (std::size_t u = 0; u < with.objects.road_users.size(); ++u) {
    if (!with.objects.road_users[u].parked) movers.insert(static_cast<std::uint32_t>(u + 1));
  }
  const int k = 110;  // at the light: the truck crossing, the queued car and cyclist waiting
  const LidarFrame fa = a.frame(k, 1), fb = b.frame(k, 1);
  const auto rays_a = by_ray(a, fa), rays_b = by_ray(b, fb);
  std::size_t kept = 0, mover_points = 0;
  for (const auto& [ray, i] : rays_a) {
    const Point& p = fa.points[i];
    const bool mover = movers.count(fa.labels[i] >> 16) > 0;
    const auto it = rays_b.find(ray);
    if (!mover) {
      // Everything else is the same return, bit for bit.
      ASSERT_NE(it, rays_b.end());
      const Point& q = fb.points[it->second];
      EXPECT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z && fa.labels[i] == fb.labels[it->second]);
      ++kept;
      continue;
    }
    ++mover_points;
    // Without the mover the ray goes on to something further, or to nothing.
    if (it != rays_b.end()) {
      const Point& q = fb.points[it->second];
      EXPECT_GT(q.x * q.x + q.y * q.y + q.z * q.z, p.x * p.x + p.y * p.y + p.z * p.z);
    }
  }
  for (std::uint32_t label : fb.labels) EXPECT_EQ(movers.count(label >> 16), 0U);
  EXPECT_GT(mover_points, 500U);
  EXPECT_EQ(kept + mover_points, fa.points.size());
  EXPECT_EQ(b.world().road_users.size(), 9U) << "the nine parked road users stay";
}

TEST(Traffic, SameScenarioGivesByteIdenticalFiles) {
  const Scenario scenario = test::load_sample("urban_traffic_vlp16");
  SimulateOptions options;
  options.frames = 3;
  const std::string dir_a = test::fresh_dir("traffic_a"), dir_b = test::fresh_dir("traffic_b");
  options.out_dir = dir_a;
  simulate_sequence(scenario, options);
  options.out_dir = dir_b;
  simulate_sequence(scenario, options);
  for (const char* name :
       {"frames/000002.bin", "labels/000002.label", "poses.tum", "scenario.yaml"}) {
    const std::string bytes = test::read_bytes(dir_a + "/" + name);
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_TRUE(bytes == test::read_bytes(dir_b + "/" + name)) << name << " differs";
  }
}

TEST(Traffic, BadKindOrPathNamesFileAndLine) {
  const std::string head =
      "path:\n"
      "  waypoints: [{x: 0.0, y: 0.0}, {x: 10.0, y: 0.0}]\n"
      "objects:\n"
      "  road_users:\n";
  auto [l1, m1] = test::parse_error(head + "    - kind: tram\n");
  EXPECT_EQ(l1, 5);
  EXPECT_NE(m1.find("car | truck | bus | pedestrian | cyclist"), std::string::npos) << m1;
  auto [l2, m2] = test::parse_error(head + "    - kind: car\n    - kind: truck\n      path: {}\n");
  EXPECT_EQ(l2, 5);
  EXPECT_NE(m2.find("road_users[0].path.waypoints needs at least two"), std::string::npos) << m2;
  auto [l3, m3] = test::parse_error(head +
                                    "    - kind: car\n"
                                    "      path:\n"
                                    "        waypoints:\n"
                                    "          - {x: 1.0, y: 2.0}\n"
                                    "          - {x: 1.0, y: 2.0}\n");
  EXPECT_EQ(l3, 9);
  EXPECT_NE(m3.find("road_users[0].path.waypoints[1] repeats"), std::string::npos) << m3;
  auto [l4, m4] = test::parse_error(head + "    - {kind: car, speed: 3.0}\n");
  EXPECT_EQ(l4, 5);
  EXPECT_NE(m4.find("unknown key 'objects.road_users[0].speed'"), std::string::npos) << m4;
}

TEST(Traffic, RouteTooLongToTabulateIsRefusedAtItsLine) {
  // 1e6 m at 5 cm/s would be 2e7 s of driving: a 160 GB table at 2 ms a row.
  const std::string head =
      "path:\n"
      "  waypoints: [{x: 0.0, y: 0.0}, {x: 10.0, y: 0.0}]\n"
      "objects:\n"
      "  road_users:\n"
      "    - kind: pedestrian\n";
  auto [line, message] = test::parse_error(
      head + "      path: {speed: 0.05, waypoints: [{x: 0.0, y: 5.0}, {x: 1.0e6, y: 5.0}]}\n");
  EXPECT_EQ(line, 6);
  EXPECT_NE(message.find("road_users[0].path may take up to 20000000 s"), std::string::npos)
      << message;
  auto [ego_line, ego_message] = test::parse_error(
      "name: x\npath:\n  speed: 0.05\n  waypoints: [{x: 0.0, y: 0.0}, {x: 1.0e6, y: 0.0}]\n");
  EXPECT_EQ(ego_line, 3);
  EXPECT_NE(ego_message.find("path may take up to"), std::string::npos) << ego_message;
}

TEST(Path, WaitStandsStillAndConstantAccelerationBrakesToAStop) {
  PathSpec spec;
  spec.turn_radius = 0.0;
  spec.speed_change = "time";
  spec.waypoints = {{0.0, 0.0, 8.0, 0.0}, {20.0, 0.0, 0.0, 5.0}, {40.0, 0.0, 8.0, 0.0}};
  const Path path(spec);
  // Braking from 8 m/s over 20 m is 1.6 m/s^2: 15 m after 2.5 s, stopped at 5 s.
  EXPECT_NEAR(path.distance_at(2.5), 15.0, 1e-3);
  EXPECT_NEAR(path.distance_at(5.05), 20.0, 1e-3);
  EXPECT_DOUBLE_EQ(path.distance_at(7.5), 20.0);
  EXPECT_FALSE(path.standing_at(2.5));
  EXPECT_TRUE(path.standing_at(7.5));
  EXPECT_FALSE(path.standing_at(12.5));
  // And 5 s more to reach 8 m/s again over the next 20 m: 15 s in all.
  EXPECT_NEAR(path.duration(), 15.0, 0.05);
  // Leaving: s = 20 + 0.8 t^2 from t = 10 s; the 5 cm/s speed floor of a standing start
  // gains about 30 ms (12 cm at 4 m/s).
  EXPECT_NEAR(path.distance_at(12.5), 25.0, 0.15);
}

}  // namespace
}  // namespace lidar_slam::sim
