#pragma once
// A simulator scenario: sensor, vehicle path, world and GPS, read from YAML. Every struct
// lists its keys once in a visit function (same pattern as config/), so loading, the
// resolved dump written next to each sequence and the docs cannot disagree.
#include <string>
#include <vector>

#include "lidar_slam/config/sensor_options.h"

namespace lidar_slam::sim {

struct SensorSpec {
  std::string model = "vlp16";  ///< vlp16 | hdl32e | hdl64e
  int columns = 0;              ///< firings per revolution; 0 = the model's own
  double rate = 0.0;            ///< revolutions per second (Hz); 0 = the model's own (10 Hz)
  double noise_sigma = 0.02;    ///< metres, Gaussian range noise
  double dropout = 0.0;         ///< probability that a return is lost
  /// Metres. A return from a foliage crown or bush (a vegetation sphere) comes from up to this
  /// far inside it, uniformly: leaves scatter the beam, so a crown is a rough volume to the
  /// sensor, not the smooth ball its bounding shape is. 0 turns it off.
  double foliage_depth = 0.3;
  double min_range = 1.0;    ///< metres
  double max_range = 100.0;  ///< metres
  /// Off: every ray of a sweep leaves from the pose at the frame stamp (a de-skewed scan).
  /// On: each firing leaves from the pose at its own time, points stay in that sensor frame.
  bool motion_distortion = false;
  ExtrinsicOptions mount;     ///< LiDAR-to-vehicle extrinsic (tilt goes here)
  LeverArmOptions lever_arm;  ///< GPS antenna in the vehicle frame
};

template <class V>
void visit(V& v, SensorSpec& o) {
  v.choice("model", o.model, "vlp16 | hdl32e | hdl64e", {"vlp16", "hdl32e", "hdl64e"});
  v.field("columns", o.columns, "firings per revolution, 0 = model default", 0.0, 16384.0);
  v.field("rate", o.rate, "revolutions per second (Hz), 0 = model default", 0.0, 100.0);
  v.field("noise_sigma", o.noise_sigma, "metres, range noise", 0.0, 10.0);
  v.field("dropout", o.dropout, "probability a return is lost", 0.0, 1.0);
  v.field("foliage_depth", o.foliage_depth, "metres, beam penetration into crowns/bushes", 0.0,
          10.0);
  v.field("min_range", o.min_range, "metres", 0.0, 1000.0);
  v.field("max_range", o.max_range, "metres", 0.1, 1000.0);
  v.field("motion_distortion", o.motion_distortion, "per-firing poses during the sweep");
  v.section("mount", o.mount, "LiDAR-to-vehicle extrinsic");
  v.section("lever_arm", o.lever_arm, "GPS antenna in the vehicle frame");
}

/// The vehicle body rests on the terrain at four wheel contacts; its frame origin is on the
/// ground below the body centre.
struct VehicleSpec {
  double wheelbase = 1.0;  ///< metres between front and rear contacts
  double track = 0.8;      ///< metres between left and right contacts
};

template <class V>
void visit(V& v, VehicleSpec& o) {
  v.field("wheelbase", o.wheelbase, "metres", 0.05, 20.0);
  v.field("track", o.track, "metres", 0.05, 10.0);
}

struct WaypointSpec {
  double x = 0.0, y = 0.0;  ///< metres, world (ENU) frame
  double speed = -1.0;      ///< m/s at this waypoint; negative = the path's default speed
  double wait = 0.0;        ///< seconds standing still at this waypoint (a stop at a light)
};

template <class V>
void visit(V& v, WaypointSpec& o) {
  v.field("x", o.x, "metres east");
  v.field("y", o.y, "metres north");
  v.field("speed", o.speed, "m/s here, negative = path default", -1.0, 100.0);
  v.field("wait", o.wait, "seconds standing still here", 0.0, 1e6);
}

inline const std::vector<std::string>& speed_change_names() {
  static const std::vector<std::string> names{"distance", "time"};
  return names;
}

/// A polyline through the waypoints with circular turns of `turn_radius` at the inner
/// waypoints; between waypoints the speed varies linearly with distance, or with time
/// (constant acceleration, how a car brakes to a stop).
struct PathSpec {
  double speed = 1.5;        ///< m/s
  double turn_radius = 3.0;  ///< metres, 0 = sharp corners
  /// distance: speed linear in distance between waypoints; time: linear in time (constant
  /// acceleration, so speed 0 at a waypoint is a clean stop instead of a long crawl).
  std::string speed_change = "distance";
  std::vector<WaypointSpec> waypoints;
};

template <class V>
void visit(V& v, PathSpec& o) {
  v.field("speed", o.speed, "default m/s", 0.05, 100.0);
  v.field("turn_radius", o.turn_radius, "metres of the turns at inner waypoints", 0.0, 1000.0);
  v.choice("speed_change", o.speed_change, "distance | time (constant acceleration)",
           speed_change_names());
  v.list("waypoints", o.waypoints, "at least two points the path goes through");
}

/// A ramp: height rises by gradient * metres along `direction_deg` between start and
/// start + length, and stays at the top beyond.
struct SlopeSpec {
  double direction_deg = 0.0;  ///< uphill direction, degrees from east towards north
  double start = 0.0;          ///< metres along the direction from the world origin
  double length = 10.0;        ///< metres
  double gradient = 0.1;       ///< rise over run
};

template <class V>
void visit(V& v, SlopeSpec& o) {
  v.field("direction_deg", o.direction_deg, "uphill direction from east", -360.0, 360.0);
  v.field("start", o.start, "metres along the direction");
  v.field("length", o.length, "metres", 0.0, 1e5);
  v.field("gradient", o.gradient, "rise over run", -5.0, 5.0);
}

/// A sinusoidal swell for rolling ground.
struct WaveSpec {
  double amplitude = 0.2;    ///< metres
  double wavelength = 20.0;  ///< metres
  double direction_deg = 0.0;
  double phase_deg = 0.0;
};

template <class V>
void visit(V& v, WaveSpec& o) {
  v.field("amplitude", o.amplitude, "metres", 0.0, 100.0);
  v.field("wavelength", o.wavelength, "metres", 0.5, 1e5);
  v.field("direction_deg", o.direction_deg, "degrees from east", -360.0, 360.0);
  v.field("phase_deg", o.phase_deg, "degrees", -360.0, 360.0);
}

/// The ground: a heightfield sampled on a grid of `cell` metres and interpolated
/// bilinearly (so the simulated ground is exactly Terrain::height).
struct TerrainSpec {
  double height = 0.0;              ///< metres, base height
  double cell = 0.5;                ///< metres, grid spacing
  std::string surface = "terrain";  ///< class of the ground away from the road
  double road_width = 0.0;          ///< metres of road centred on the path, 0 = none
  double sidewalk_width = 0.0;      ///< metres of sidewalk either side of the road
  std::vector<SlopeSpec> slopes;
  std::vector<WaveSpec> waves;
};

inline const std::vector<std::string>& surface_names() {
  static const std::vector<std::string> names{"terrain", "road", "sidewalk", "floor"};
  return names;
}

template <class V>
void visit(V& v, TerrainSpec& o) {
  v.field("height", o.height, "metres, base height");
  v.field("cell", o.cell, "metres, heightfield grid spacing", 0.05, 10.0);
  v.choice("surface", o.surface, "terrain | road | sidewalk | floor", surface_names());
  v.field("road_width", o.road_width, "metres of road along the path, 0 = none", 0.0, 100.0);
  v.field("sidewalk_width", o.sidewalk_width, "metres of sidewalk beside the road", 0.0, 100.0);
  v.list("slopes", o.slopes, "ramps");
  v.list("waves", o.waves, "sinusoidal swells");
}

/// Box classes a scenario may give.
inline const std::vector<std::string>& box_label_names() {
  static const std::vector<std::string> names{"building", "vegetation", "pole",
                                              "car",      "ceiling",    "table"};
  return names;
}

/// A box standing on the terrain (base at the lowest ground under it, plus z).
struct BoxSpec {
  double x = 0.0, y = 0.0;                           ///< centre of the footprint
  double z = 0.0;                                    ///< metres of the base above the ground
  double length = 10.0, width = 10.0, height = 5.0;  ///< along its x, its y, up
  double yaw_deg = 0.0;
  std::string label = "building";
};

template <class V>
void visit(V& v, BoxSpec& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("z", o.z, "metres of the base above the ground", -100.0, 1000.0);
  v.field("length", o.length, "metres along its x", 0.01, 1e4);
  v.field("width", o.width, "metres along its y", 0.01, 1e4);
  v.field("height", o.height, "metres", 0.01, 1e4);
  v.field("yaw_deg", o.yaw_deg, "degrees", -360.0, 360.0);
  v.choice("label", o.label, "class of its points", box_label_names());
}

/// A wall from (x0, y0) to (x1, y1) standing on the ground.
struct WallSpec {
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 0.0;
  double height = 3.0, thickness = 0.2;
  std::string label = "building";
};

template <class V>
void visit(V& v, WallSpec& o) {
  v.field("x0", o.x0, "metres");
  v.field("y0", o.y0, "metres");
  v.field("x1", o.x1, "metres");
  v.field("y1", o.y1, "metres");
  v.field("height", o.height, "metres", 0.01, 1e4);
  v.field("thickness", o.thickness, "metres", 0.01, 100.0);
  v.choice("label", o.label, "class of its points", box_label_names());
}

struct PoleSpec {
  double x = 0.0, y = 0.0;
  double radius = 0.1, height = 4.0;
};

template <class V>
void visit(V& v, PoleSpec& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("radius", o.radius, "metres", 0.01, 10.0);
  v.field("height", o.height, "metres", 0.1, 100.0);
}

/// A trunk with an irregular crown of a few overlapping spheres.
struct TreeSpec {
  double x = 0.0, y = 0.0;
  double height = 6.0;        ///< metres to the crown top
  double crown_radius = 2.0;  ///< metres
  double trunk_radius = 0.15;
};

template <class V>
void visit(V& v, TreeSpec& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("height", o.height, "metres to the crown top", 0.5, 100.0);
  v.field("crown_radius", o.crown_radius, "metres", 0.1, 30.0);
  v.field("trunk_radius", o.trunk_radius, "metres", 0.01, 5.0);
}

/// A parked car (body and cabin boxes, 4.4 m x 1.8 m x 1.6 m).
struct CarSpec {
  double x = 0.0, y = 0.0, yaw_deg = 0.0;
};

template <class V>
void visit(V& v, CarSpec& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("yaw_deg", o.yaw_deg, "degrees", -360.0, 360.0);
}

/// A flat ceiling slab over a rectangle; z is its underside above the ground.
struct CeilingSpec {
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;
  double z = 3.0, thickness = 0.2;
};

template <class V>
void visit(V& v, CeilingSpec& o) {
  v.field("x0", o.x0, "metres");
  v.field("y0", o.y0, "metres");
  v.field("x1", o.x1, "metres");
  v.field("y1", o.y1, "metres");
  v.field("z", o.z, "metres of the underside above the ground", 0.1, 1000.0);
  v.field("thickness", o.thickness, "metres", 0.01, 100.0);
}

/// A table: top slab and four legs.
struct TableSpec {
  double x = 0.0, y = 0.0;
  double length = 1.6, width = 0.8, height = 0.75, yaw_deg = 0.0;
};

template <class V>
void visit(V& v, TableSpec& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("length", o.length, "metres", 0.1, 100.0);
  v.field("width", o.width, "metres", 0.1, 100.0);
  v.field("height", o.height, "metres of the top above the floor", 0.1, 10.0);
  v.field("yaw_deg", o.yaw_deg, "degrees", -360.0, 360.0);
}

/// Objects placed at random (world_seed) in a rectangle, away from the path.
struct ScatterSpec {
  std::string kind = "bush";  ///< bush | tree | pole
  int count = 0;
  double x0 = 0.0, y0 = 0.0, x1 = 10.0, y1 = 10.0;
  double min_path_distance = 3.0;         ///< metres kept clear either side of the path
  double size_min = 0.4, size_max = 1.2;  ///< metres: bush/crown radius, pole height / 4
};

template <class V>
void visit(V& v, ScatterSpec& o) {
  v.choice("kind", o.kind, "bush | tree | pole", {"bush", "tree", "pole"});
  v.field("count", o.count, "objects", 0.0, 1e6);
  v.field("x0", o.x0, "metres");
  v.field("y0", o.y0, "metres");
  v.field("x1", o.x1, "metres");
  v.field("y1", o.y1, "metres");
  v.field("min_path_distance", o.min_path_distance, "metres kept clear of the path", 0.0, 1e4);
  v.field("size_min", o.size_min, "metres", 0.05, 100.0);
  v.field("size_max", o.size_max, "metres", 0.05, 100.0);
}

inline const std::vector<std::string>& road_user_kinds() {
  static const std::vector<std::string> names{"car", "truck", "bus", "pedestrian", "cyclist"};
  return names;
}

/// Another road user with its own path and speeds. It is at its first waypoint at `start`
/// seconds of sequence time (negative: it set off before the first frame), faces along its
/// path and stays at the last waypoint once there. Its points are labelled with the
/// SemanticKITTI moving class while it moves and the static class while it stands (waiting,
/// parked, or at the end of its path); the instance id (high 16 bits) is its index + 1.
struct RoadUserSpec {
  std::string kind = "car";  ///< car | truck | bus | pedestrian | cyclist
  bool parked = false;       ///< stays at the first waypoint, facing the second, all along
  double start = 0.0;        ///< seconds of sequence time at which it leaves its first waypoint
  PathSpec path;             ///< waypoints, speeds and waits
};

template <class V>
void visit(V& v, RoadUserSpec& o) {
  v.choice("kind", o.kind, "car | truck | bus | pedestrian | cyclist", road_user_kinds());
  v.field("parked", o.parked, "never moves (static class)");
  v.field("start", o.start, "seconds of sequence time at the first waypoint", -1e6, 1e6);
  v.section("path", o.path, "its route and speeds");
}

struct ObjectsSpec {
  std::vector<BoxSpec> boxes;
  std::vector<WallSpec> walls;
  std::vector<PoleSpec> poles;
  std::vector<TreeSpec> trees;
  std::vector<CarSpec> cars;
  std::vector<CeilingSpec> ceilings;
  std::vector<TableSpec> tables;
  std::vector<ScatterSpec> scatter;
  std::vector<RoadUserSpec> road_users;
};

template <class V>
void visit(V& v, ObjectsSpec& o) {
  v.list("boxes", o.boxes, "buildings and other boxes");
  v.list("walls", o.walls, "walls between two points");
  v.list("poles", o.poles, "vertical cylinders");
  v.list("trees", o.trees, "trunk and crown");
  v.list("cars", o.cars, "parked cars");
  v.list("ceilings", o.ceilings, "ceiling slabs");
  v.list("tables", o.tables, "tables");
  v.list("scatter", o.scatter, "randomly placed bushes, trees or poles");
  v.list("road_users", o.road_users, "cars, trucks, buses, pedestrians, cyclists");
}

/// Seconds from the start of the sequence.
struct StretchSpec {
  double start = 0.0, end = 0.0;
};

template <class V>
void visit(V& v, StretchSpec& o) {
  v.field("start", o.start, "seconds from the first frame", 0.0, 1e7);
  v.field("end", o.end, "seconds from the first frame", 0.0, 1e7);
}

struct GeoOriginSpec {
  double lat = 47.0, lon = 8.0, alt = 400.0;  ///< degrees, degrees, metres (ellipsoidal)
};

template <class V>
void visit(V& v, GeoOriginSpec& o) {
  v.field("lat", o.lat, "degrees", -90.0, 90.0);
  v.field("lon", o.lon, "degrees", -180.0, 180.0);
  v.field("alt", o.alt, "metres, ellipsoidal", -1e4, 1e5);
}

/// The RTK receiver. Positions are the antenna (vehicle pose * lever arm) with white noise
/// when fixed, plus a slowly wandering bias while float; lost epochs are logged as no-fix.
struct GpsSpec {
  GeoOriginSpec origin;                 ///< geodetic position of the world origin
  double rate = 10.0;                   ///< Hz
  double sigma_horizontal = 0.015;      ///< metres per axis, RTK fixed
  double sigma_vertical = 0.03;         ///< metres, RTK fixed
  double float_sigma_horizontal = 0.3;  ///< metres, RTK float bias
  double float_sigma_vertical = 0.5;    ///< metres, RTK float bias
  double float_correlation_s = 10.0;    ///< seconds, time constant of the float bias
  /// Seconds added to every GPS stamp (receiver clock minus LiDAR clock).
  double clock_offset = 0.0;
  std::vector<StretchSpec> float_stretches;
  std::vector<StretchSpec> lost_stretches;
};

template <class V>
void visit(V& v, GpsSpec& o) {
  v.section("origin", o.origin, "geodetic position of the world origin");
  v.field("rate", o.rate, "Hz", 0.1, 1000.0);
  v.field("sigma_horizontal", o.sigma_horizontal, "metres per axis when RTK fixed", 0.0, 100.0);
  v.field("sigma_vertical", o.sigma_vertical, "metres when RTK fixed", 0.0, 100.0);
  v.field("float_sigma_horizontal", o.float_sigma_horizontal, "metres of float bias", 0.0, 1000.0);
  v.field("float_sigma_vertical", o.float_sigma_vertical, "metres of float bias", 0.0, 1000.0);
  v.field("float_correlation_s", o.float_correlation_s, "seconds, float bias time constant", 0.01,
          1e6);
  v.field("clock_offset", o.clock_offset, "seconds added to GPS stamps", -1e6, 1e6);
  v.list("float_stretches", o.float_stretches, "RTK float intervals");
  v.list("lost_stretches", o.lost_stretches, "no-fix intervals");
}

struct Scenario {
  std::string name = "scenario";
  int seed = 1;        ///< noise seed (sensor and GPS); --seed overrides it
  int world_seed = 1;  ///< placement of scattered objects and tree crowns
  int frames = 0;      ///< default frame count; 0 = until the end of the path
  std::string start_time = "2024-05-01 12:00:00";  ///< UTC of the first frame
  /// false: every road user that is not parked is left out (same scene, no traffic), so
  /// runs with and without traffic can be compared; `simulate --no-traffic` sets it.
  bool traffic = true;
  SensorSpec sensor;
  VehicleSpec vehicle;
  PathSpec path;
  TerrainSpec terrain;
  ObjectsSpec objects;
  GpsSpec gps;
};

template <class V>
void visit(V& v, Scenario& o) {
  v.field("name", o.name, "free text");
  v.field("seed", o.seed, "noise seed", 0.0, 2147483647.0);
  v.field("world_seed", o.world_seed, "seed of scattered objects", 0.0, 2147483647.0);
  v.field("frames", o.frames, "default frame count, 0 = whole path", 0.0, 1e7);
  v.field("start_time", o.start_time, "UTC date-time of the first frame");
  v.field("traffic", o.traffic, "false = leave out every road user that is not parked");
  v.section("sensor", o.sensor, "simulated LiDAR");
  v.section("vehicle", o.vehicle, "vehicle body");
  v.section("path", o.path, "ego motion");
  v.section("terrain", o.terrain, "ground heightfield");
  v.section("objects", o.objects, "things standing on the ground");
  v.section("gps", o.gps, "RTK-GPS receiver");
}

/// Reads a scenario over the defaults. Unknown keys, wrong types, out-of-range values and
/// unknown names are input errors naming the file and line; cross-field checks run last.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& yaml_text, const std::string& name);
/// The resolved scenario as YAML; parse_scenario(dump_scenario(s)) reproduces s.
std::string dump_scenario(const Scenario& scenario);
/// Seconds since the Unix epoch of start_time.
double start_epoch(const Scenario& scenario);

}  // namespace lidar_slam::sim
