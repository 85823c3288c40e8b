#include "lidar_slam/sim/world.h"

#include <algorithm>
#include <cmath>

#include "lidar_slam/io/labels.h"
#include "lidar_slam/sim/body_shapes.h"
#include "lidar_slam/sim/random.h"

namespace lidar_slam::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
// Solids sink this far below the lowest ground under them, so no gap shows on slopes.
constexpr double kSink = 0.3;
// Terrain is gridded this far beyond the sensor's reach from the path.
constexpr double kMarginBeyondRange = 5.0;

std::uint32_t box_label(const std::string& name) {
  if (name == "vegetation") return label_id::kVegetation;
  if (name == "pole") return label_id::kPole;
  if (name == "car") return label_id::kCar;
  if (name == "ceiling") return label_id::kCeiling;
  if (name == "table") return label_id::kTable;
  return label_id::kBuilding;
}

class Builder {
 public:
  Builder(World& world, std::uint64_t seed) : world_(world), rng_(mix_seed(seed, 0x3057)) {}

  void box(double x, double y, double z, double length, double width, double height, double yaw,
           std::uint32_t label) {
    const double ground = lowest_ground(world_.terrain, x, y, length / 2, width / 2, yaw);
    // A box on the ground sinks into it; a raised one (z > 0) hangs where it is told.
    const double sink = z > 0.0 ? 0.0 : kSink;
    add(make_box(x, y, ground + z - sink, {length, width, height + sink}, yaw, label));
  }

  void wall(const WallSpec& w) {
    const double dx = w.x1 - w.x0, dy = w.y1 - w.y0;
    box(0.5 * (w.x0 + w.x1), 0.5 * (w.y0 + w.y1), 0.0, std::hypot(dx, dy) + w.thickness,
        w.thickness, w.height, std::atan2(dy, dx), box_label(w.label));
  }

  void pole(double x, double y, double radius, double height) {
    const double base = lowest_ground(world_.terrain, x, y, radius, radius, 0.0) - kSink;
    add(make_cylinder(x, y, base, base + kSink + height, radius, label_id::kPole));
  }

  /// A trunk under a main crown sphere and three smaller ones pushed out at random, so
  /// crowns are lumpy rather than perfect balls.
  void tree(const TreeSpec& t) {
    const double ground = world_.terrain.height(t.x, t.y);
    const double top = ground + t.height;
    const double r = std::min(t.crown_radius, 0.45 * t.height);
    const double crown_z = top - r;
    add(make_cylinder(t.x, t.y, ground - kSink, crown_z, t.trunk_radius, label_id::kVegetation));
    add(make_sphere({t.x, t.y, crown_z}, r, label_id::kVegetation));
    for (int k = 0; k < 3; ++k) {
      const double angle = rng_.uniform(0.0, 2.0 * M_PI);
      const double out = rng_.uniform(0.3, 0.6) * r;
      const double sub = rng_.uniform(0.45, 0.7) * r;
      add(make_sphere({t.x + out * std::cos(angle), t.y + out * std::sin(angle),
                       crown_z + rng_.uniform(-0.3, 0.2) * r},
                      sub, label_id::kVegetation));
    }
  }

  /// One to three half-buried spheres.
  void bush(double x, double y, double radius) {
    const int parts = 1 + static_cast<int>(rng_.uniform() * 3.0);
    for (int k = 0; k < parts; ++k) {
      const double angle = rng_.uniform(0.0, 2.0 * M_PI);
      const double out = k == 0 ? 0.0 : rng_.uniform(0.3, 0.8) * radius;
      const double px = x + out * std::cos(angle), py = y + out * std::sin(angle);
      const double r = (k == 0 ? 1.0 : rng_.uniform(0.5, 0.8)) * radius;
      add(make_sphere({px, py, world_.terrain.height(px, py) + 0.2 * r}, r, label_id::kVegetation));
    }
  }

  /// A parked car: the same body as a road user of kind car.
  void car(const CarSpec& c) {
    const double yaw = c.yaw_deg * kDeg;
    const Body& body = body_of("car");
    const double base =
        lowest_ground(world_.terrain, c.x, c.y, body.half_length, body.half_width, yaw);
    for (const BodyPart& part : body.parts) {
      add(place_part(part, c.x, c.y, base, yaw, label_id::kCar));
    }
  }

  void ceiling(const CeilingSpec& c) {
    const double x = 0.5 * (c.x0 + c.x1), y = 0.5 * (c.y0 + c.y1);
    const double floor = world_.terrain.height(x, y);
    add(make_box(x, y, floor + c.z, {std::abs(c.x1 - c.x0), std::abs(c.y1 - c.y0), c.thickness},
                 0.0, label_id::kCeiling));
  }

  void table(const TableSpec& t) {
    const double yaw = t.yaw_deg * kDeg;
    const double floor = world_.terrain.height(t.x, t.y);
    const double top = 0.04;
    add(make_box(t.x, t.y, floor + t.height - top, {t.length, t.width, top}, yaw,
                 label_id::kTable));
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (double a : {-1.0, 1.0}) {
      for (double b : {-1.0, 1.0}) {
        const double lx = a * (t.length / 2 - 0.05), ly = b * (t.width / 2 - 0.05);
        add(make_box(t.x + c * lx - s * ly, t.y + s * lx + c * ly, floor - kSink,
                     {0.05, 0.05, kSink + t.height - top}, yaw, label_id::kTable));
      }
    }
  }

  void scatter(const ScatterSpec& sc, const Path& path) {
    int placed = 0;
    for (int attempt = 0; placed < sc.count && attempt < 50 * sc.count; ++attempt) {
      const double x = rng_.uniform(sc.x0, sc.x1), y = rng_.uniform(sc.y0, sc.y1);
      const double size = rng_.uniform(sc.size_min, sc.size_max);
      if (path.distance_to({x, y}) < sc.min_path_distance + size) continue;
      if (sc.kind == "tree") {
        tree({x, y, 3.0 * size + 2.0, size, 0.1 + 0.05 * size});
      } else if (sc.kind == "pole") {
        pole(x, y, 0.08, 4.0 * size);
      } else {
        bush(x, y, size);
      }
      ++placed;
    }
  }

 private:
  void add(const Primitive& p) { world_.primitives.push_back(p); }

  World& world_;
  Rng rng_;
};

}  // namespace

World build_world(const Scenario& scenario, const Path& path) {
  World world{
      Terrain(scenario.terrain, path, scenario.sensor.max_range + kMarginBeyondRange), {}, {}};
  Builder b(world, static_cast<std::uint64_t>(scenario.world_seed));
  const ObjectsSpec& o = scenario.objects;
  for (const BoxSpec& x : o.boxes) {
    b.box(x.x, x.y, x.z, x.length, x.width, x.height, x.yaw_deg * kDeg, box_label(x.label));
  }
  for (const WallSpec& w : o.walls) b.wall(w);
  for (const PoleSpec& p : o.poles) b.pole(p.x, p.y, p.radius, p.height);
  for (const TreeSpec& t : o.trees) b.tree(t);
  for (const CarSpec& c : o.cars) b.car(c);
  for (const CeilingSpec& c : o.ceilings) b.ceiling(c);
  for (const TableSpec& t : o.tables) b.table(t);
  for (const ScatterSpec& s : o.scatter) b.scatter(s, path);
  for (std::size_t k = 0; k < o.road_users.size(); ++k) {
    const RoadUserSpec& u = o.road_users[k];
    // The instance id stays the index in the scenario, with or without traffic.
    if (scenario.traffic || u.parked) world.road_users.emplace_back(u, k + 1);
  }
  return world;
}

}  // namespace lidar_slam::sim
