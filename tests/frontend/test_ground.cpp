#include <gtest/gtest.h>

#include <string>

#include "frontend/synthetic_scene.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam {
namespace {

using test::Box;
using test::Scene;

struct Counts {
  int floor_cells = 0;      // cells whose ray hit the floor
  int floor_as_ground = 0;  // of those, labelled ground
  int other_as_ground = 0;  // non-floor cells labelled ground
};

Counts count(const RangeImage& image, const std::vector<int>& surfaces, const GroundLabels& g,
             int surface_of_interest = 0) {
  Counts c;
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    const bool ground = g.cells[cell] == GroundLabel::kGround;
    if (surfaces[cell] == surface_of_interest) {
      ++c.floor_cells;
      c.floor_as_ground += ground;
    } else if (ground) {
      ++c.other_as_ground;
    }
    if (!image.valid(static_cast<int>(cell))) {
      EXPECT_EQ(g.cells[cell], GroundLabel::kNoReturn);
    }
  }
  return c;
}

GroundLabels run(const std::string& method, const SensorOptions& sensor, const RangeImage& image,
                 GroundOptions ground = {}) {
  ground.gpf.sensor_height = sensor.mount.z;
  return make_ground_extractor(method, ground, sensor)->extract(image);
}

TEST(GroundFactory, NamesAndUnknownMethod) {
  const SensorOptions sensor = test::vlp16();
  const GroundOptions ground;
  for (const std::string name : {"lego", "refined", "gpf"}) {
    EXPECT_EQ(make_ground_extractor(name, ground, sensor)->name(), name);
  }
  try {
    make_ground_extractor("ransac", ground, sensor);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(std::string(e.what()).find("ransac"), std::string::npos);
  }
}

// A floor and a box taller than the sensor 6 m ahead.
Scene floor_and_box() {
  Scene scene;
  scene.boxes.push_back({{6.F, -1.F, 0.F}, {8.F, 1.F, 2.F}});
  return scene;
}

TEST(Ground, FlatFloorAndBoxExactGroundSets) {
  const SensorOptions sensor = test::vlp16_on_mast();
  const test::SyntheticScan s = test::simulate(sensor, floor_and_box());
  const RangeImage image = project_scan(s.scan, sensor);
  const std::vector<int> surfaces = test::cell_surfaces(image, s);
  const GroundOptions options;

  // refined: exactly the floor.
  const GroundLabels refined = run("refined", sensor, image);
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    EXPECT_EQ(refined.cells[cell] == GroundLabel::kGround, surfaces[cell] == 0) << cell;
  }
  // lego: exactly the floor cells up to ground_scan_index (rows above cannot be ground).
  const GroundLabels lego = run("lego", sensor, image);
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    const int row = static_cast<int>(cell) / image.cols;
    EXPECT_EQ(lego.cells[cell] == GroundLabel::kGround,
              surfaces[cell] == 0 && row <= options.lego.ground_scan_index)
        << cell;
  }
  // gpf: the floor plus the box's returns within distance_threshold of it.
  const GroundLabels gpf = run("gpf", sensor, image);
  int low_box_cells = 0;
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    const bool low = surfaces[cell] > 0 && image.point[cell].z() < options.gpf.distance_threshold;
    low_box_cells += low;
    EXPECT_EQ(gpf.cells[cell] == GroundLabel::kGround, surfaces[cell] == 0 || low) << cell;
  }
  EXPECT_GT(low_box_cells, 0);  // the scene does test gpf's known weakness
}

TEST(Ground, TiltedSensorWithMountConfigured) {
  // Nose down by 10 deg: in the sensor frame the floor slopes by +-10 deg front to back.
  const SensorOptions tilted = test::vlp16_on_mast(10.0);
  const test::SyntheticScan s = test::simulate(tilted, Scene{});
  const RangeImage image = project_scan(s.scan, tilted);
  const std::vector<int> surfaces = test::cell_surfaces(image, s);
  GroundOptions ground;
  ground.lego.ground_scan_index = 10;  // the tilt makes more beams see the floor ahead

  for (const std::string method : {"refined", "gpf"}) {
    const Counts c = count(image, surfaces, run(method, tilted, image, ground));
    EXPECT_GT(c.floor_cells, 10000);
    EXPECT_EQ(c.floor_as_ground, c.floor_cells) << method;
    EXPECT_EQ(c.other_as_ground, 0) << method;
  }
  // lego sees level ground once the mount is applied, so even a 2 deg slope threshold keeps
  // every floor cell the rule can reach; without the mount the floor slopes by up to 10 deg.
  ground.lego.slope_threshold_deg = 2.0;
  const GroundLabels lego = run("lego", tilted, image, ground);
  const int gsi = ground.lego.ground_scan_index;
  const auto floor_at = [&](int row, int col) {
    return row >= 0 && row < image.rows &&
           surfaces[static_cast<std::size_t>(image.index(row, col))] == 0;
  };
  int lego_candidates = 0;
  int lego_found = 0;
  for (int row = 0; row <= gsi; ++row) {
    for (int col = 0; col < image.cols; ++col) {
      if (!floor_at(row, col)) continue;
      // Ground from the pair above, or from the pair below unless the quirk resets it
      // because the cell above is empty.
      const bool above = row < gsi && floor_at(row + 1, col);
      const bool above_empty = row < gsi && !image.valid(image.index(row + 1, col));
      const bool below = row > 0 && floor_at(row - 1, col);
      if (!(above || (below && !above_empty))) continue;
      ++lego_candidates;
      lego_found +=
          lego.cells[static_cast<std::size_t>(image.index(row, col))] == GroundLabel::kGround;
    }
  }
  EXPECT_GT(lego_candidates, 5000);
  EXPECT_EQ(lego_found, lego_candidates);

  SensorOptions unconfigured = tilted;
  unconfigured.mount.pitch_deg = 0.0;
  const RangeImage raw = project_scan(s.scan, unconfigured);
  const GroundLabels lego_raw = run("lego", unconfigured, raw, ground);
  int lego_raw_found = 0;
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    lego_raw_found += surfaces[cell] == 0 && lego_raw.cells[cell] == GroundLabel::kGround;
  }
  std::printf(
      "tilted 10 deg, lego with 2 deg threshold: %d floor cells with the mount, %d without\n",
      lego_found, lego_raw_found);
  EXPECT_LT(lego_raw_found, lego_found / 2);
}

TEST(Ground, TableTopInTheLowRowsIsLegoGroundButNotRefined) {
  // A 0.4 m high table 2.2-3.8 m ahead: its top is seen by rows 4 and 5 (-7 and -5 deg),
  // below LeGO's ground_scan_index 7 but above the refined seed rows 0-3.
  const SensorOptions sensor = test::vlp16_on_mast();
  Scene scene;
  scene.boxes.push_back({{2.2F, -0.6F, 0.F}, {3.8F, 0.6F, 0.4F}});
  const test::SyntheticScan s = test::simulate(sensor, scene);
  const RangeImage image = project_scan(s.scan, sensor);
  const std::vector<int> surfaces = test::cell_surfaces(image, s);
  std::vector<int> top(surfaces.size(), -1);  // 1 where the ray hit the table's top face
  int top_cells = 0;
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    if (surfaces[cell] == 1 && image.point[cell].z() > 0.399F) {
      top[cell] = 1;
      ++top_cells;
    }
  }
  ASSERT_GT(top_cells, 150);  // more than the 100-point cluster threshold: size alone fails

  const Counts lego = count(image, top, run("lego", sensor, image), 1);
  const Counts refined_top = count(image, top, run("refined", sensor, image), 1);
  const Counts refined_floor = count(image, surfaces, run("refined", sensor, image), 0);
  std::printf("table top cells %d: lego ground %d, refined ground %d; refined floor %d / %d\n",
              top_cells, lego.floor_as_ground, refined_top.floor_as_ground,
              refined_floor.floor_as_ground, refined_floor.floor_cells);
  EXPECT_GT(lego.floor_as_ground, top_cells * 9 / 10);
  EXPECT_EQ(refined_top.floor_as_ground, 0);
  EXPECT_EQ(refined_floor.other_as_ground, 0);
  EXPECT_EQ(refined_floor.floor_as_ground, refined_floor.floor_cells);
}

TEST(Ground, RefinedRejectsSmallFlatPatchesInTheSeedRows) {
  // A 0.3 m wide step stool right next to the sensor: flat, seeded, but under 100 cells.
  const SensorOptions sensor = test::vlp16_on_mast();
  Scene scene;
  scene.boxes.push_back({{1.0F, 1.0F, 0.F}, {1.3F, 1.3F, 0.35F}});
  const test::SyntheticScan s = test::simulate(sensor, scene);
  const RangeImage image = project_scan(s.scan, sensor);
  const std::vector<int> surfaces = test::cell_surfaces(image, s);
  int top_cells = 0;
  for (std::size_t cell = 0; cell < surfaces.size(); ++cell) {
    top_cells += surfaces[cell] == 1 && image.point[cell].z() > 0.349F;
  }
  EXPECT_GT(top_cells, 10);   // the stool's top is seen ...
  EXPECT_LT(top_cells, 100);  // ... and is a small cluster
  const Counts lego = count(image, surfaces, run("lego", sensor, image), 0);
  EXPECT_GT(lego.other_as_ground, 0);  // LeGO's rule takes it for ground
  const Counts refined = count(image, surfaces, run("refined", sensor, image), 0);
  EXPECT_EQ(refined.other_as_ground, 0);
  EXPECT_EQ(refined.floor_as_ground, refined.floor_cells);
}

TEST(Ground, RefinedStopsAtTheFootOfCorridorWalls) {
  // indoor_corridor's geometry: a VLP-16 0.6 m up, pitched 10 deg nose down, between walls
  // 1.3 m to each side. Where a ring crosses from the floor onto a wall, its first wall cells
  // are millimetres above the floor: level with it along the ring and from the ring below.
  SensorOptions sensor = test::vlp16_on_mast(10.0);
  sensor.mount.z = 0.6;
  Scene scene;
  scene.boxes.push_back({{-30.F, 1.3F, 0.F}, {30.F, 1.4F, 2.7F}});
  scene.boxes.push_back({{-30.F, -1.4F, 0.F}, {30.F, -1.3F, 2.7F}});
  const test::SyntheticScan s = test::simulate(sensor, scene);
  const RangeImage image = project_scan(s.scan, sensor);
  const std::vector<int> surfaces = test::cell_surfaces(image, s);

  GroundOptions ground;
  const Counts refined = count(image, surfaces, run("refined", sensor, image, ground), 0);
  ground.refined.wall_angle_deg = 90.0;  // the wall-foot rule off
  const Counts without_rule = count(image, surfaces, run("refined", sensor, image, ground), 0);
  const Counts lego = count(image, surfaces, run("lego", sensor, image, ground), 0);
  std::printf(
      "corridor: %d floor cells; wall cells as ground: refined %d, without the wall-foot "
      "rule %d, lego %d; floor found: refined %d, lego %d\n",
      refined.floor_cells, refined.other_as_ground, without_rule.other_as_ground,
      lego.other_as_ground, refined.floor_as_ground, lego.floor_as_ground);
  EXPECT_GT(without_rule.other_as_ground, 20);  // the scene does reach the wall's foot
  EXPECT_EQ(refined.other_as_ground, 0);
  // Only floor cells in the corner, with the wall straight above them, are given up.
  EXPECT_GT(refined.floor_as_ground, refined.floor_cells * 95 / 100);
}

TEST(Ground, LegoOverwriteQuirkResetsLowerCellOfAnIncompletePair) {
  // Three rows in one column: rows 0 and 1 on the floor, row 2 empty.
  SensorOptions sensor = test::vlp16();
  RangeImage image;
  image.rows = 3;
  image.cols = 1;
  image.range = {5.F, 6.F, std::numeric_limits<float>::infinity()};
  image.point = {{5.F, 0.F, -1.F}, {6.F, 0.F, -1.F}, Eigen::Vector3f::Constant(NAN)};
  GroundOptions ground;
  ground.lego.ground_scan_index = 2;
  const GroundLabels labels = make_ground_extractor("lego", ground, sensor)->extract(image);
  // Pair (0,1) marks both ground; pair (1,2) has an empty cell and resets row 1.
  EXPECT_EQ(labels.cells[0], GroundLabel::kGround);
  EXPECT_EQ(labels.cells[1], GroundLabel::kNonGround);
  EXPECT_EQ(labels.cells[2], GroundLabel::kNoReturn);
}

TEST(Ground, LegoMountAngleShiftsTheThreshold) {
  RangeImage image;
  image.rows = 2;
  image.cols = 1;
  image.range = {5.F, 6.F};
  // The pair rises by 15 deg.
  image.point = {{5.F, 0.F, 0.F}, {6.F, 0.F, static_cast<float>(std::tan(15.0 * M_PI / 180))}};
  GroundOptions ground;
  ground.lego.ground_scan_index = 1;
  const SensorOptions sensor = test::vlp16();
  EXPECT_EQ(make_ground_extractor("lego", ground, sensor)->extract(image).cells[0],
            GroundLabel::kNonGround);
  ground.lego.sensor_mount_angle_deg = 6.0;
  EXPECT_EQ(make_ground_extractor("lego", ground, sensor)->extract(image).cells[0],
            GroundLabel::kGround);
}

}  // namespace
}  // namespace lidar_slam
