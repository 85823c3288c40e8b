#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "lidar_slam/io/labels.h"
#include "lidar_slam/report/ground_metrics.h"
#include "lidar_slam/report/ground_table.h"

namespace lidar_slam {
namespace {

/// A one-row image holding the given points (cell i = point i).
RangeImage image_of(const std::vector<Eigen::Vector3f>& points) {
  RangeImage image;
  image.rows = 1;
  image.cols = static_cast<int>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    image.point.push_back(points[i]);
    image.range.push_back(points[i].norm());
    image.time.push_back(NAN);
    image.source_index.push_back(static_cast<std::int32_t>(i));
  }
  return image;
}

GroundLabels labels_of(const std::vector<bool>& ground) {
  GroundLabels g;
  g.rows = 1;
  g.cols = static_cast<int>(ground.size());
  for (bool b : ground) g.cells.push_back(b ? GroundLabel::kGround : GroundLabel::kNonGround);
  return g;
}

TEST(GroundMetrics, PrecisionRecallF1KnownCounts) {
  // Six points: truth road, road, terrain, car, building, road; called ground: 1 1 0 1 0 0.
  RangeImage image = image_of(std::vector<Eigen::Vector3f>(6, Eigen::Vector3f(5, 0, -1)));
  image.source_index = {5, 0, 1, 2, 3, 4};  // cells may come from any point
  const std::vector<std::uint32_t> labels = {
      label_id::kRoad,     label_id::kTerrain, label_id::kCar,
      label_id::kBuilding, label_id::kRoad,    label_id::kRoad | (7U << 16)};  // instance bits
  const GroundLabels called = labels_of({true, true, false, true, false, false});
  // cell: 0->pt5 road called, 1->pt0 road called, 2->pt1 terrain missed, 3->pt2 car false,
  // 4->pt3 building right, 5->pt4 road missed.
  const LabelScore s = score_against_labels(image, called, labels);
  EXPECT_EQ(s.true_positive, 2U);
  EXPECT_EQ(s.false_positive, 1U);
  EXPECT_EQ(s.false_negative, 2U);
  EXPECT_EQ(s.true_negative, 1U);
  EXPECT_DOUBLE_EQ(s.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.f1, 4.0 / 7.0);
}

TEST(GroundMetrics, MovingPointsAreNonGroundAndCountedWhenCalledGround) {
  // Truth: moving car, moving truck (instance 3), road, parked car, moving person; called
  // ground: 1 0 1 1 1. Two of the three moving points were called ground.
  const RangeImage image = image_of(std::vector<Eigen::Vector3f>(5, Eigen::Vector3f(5, 0, -1)));
  const std::vector<std::uint32_t> labels = {label_id::kMovingCar,
                                             label_id::kMovingTruck | (3U << 16), label_id::kRoad,
                                             label_id::kCar, label_id::kMovingPerson};
  const LabelScore s =
      score_against_labels(image, labels_of({true, false, true, true, true}), labels);
  EXPECT_EQ(s.moving, 3U);
  EXPECT_EQ(s.moving_called_ground, 2U);
  EXPECT_EQ(s.true_positive, 1U);
  EXPECT_EQ(s.false_positive, 3U) << "moving points called ground are false positives";
  EXPECT_EQ(s.true_negative, 1U);
  FrameGroundScore f;
  f.method = "m";
  f.labelled = true;
  f.label = s;
  const std::vector<MethodGroundSummary> summary = summarize_ground({f, f});
  EXPECT_EQ(summary[0].pooled.moving, 6U);
  EXPECT_EQ(summary[0].pooled.moving_called_ground, 4U);
  EXPECT_NE(ground_table_markdown(summary).find("| 6 | 4 (66.67 %) |"), std::string::npos)
      << ground_table_markdown(summary);
  const auto json = nlohmann::json::parse(ground_table_json(summary, {f}));
  EXPECT_EQ(json["methods"][0]["pooled"]["moving_called_ground"], 4);
  EXPECT_EQ(json["frames"][0]["moving_points"], 3);
}

TEST(GroundMetrics, UndefinedScoresAreNaN) {
  const RangeImage image = image_of({{5, 0, -1}});
  const LabelScore s = score_against_labels(image, labels_of({false}), {label_id::kCar});
  EXPECT_TRUE(std::isnan(s.precision));
  EXPECT_TRUE(std::isnan(s.recall));
  EXPECT_TRUE(std::isnan(s.f1));
}

TEST(GroundMetrics, GeometryOfASaddleFloorAndATableTop) {
  // Cells of 1 m from x = 4..9, y = -2..2 at z = -1.73 +- 0.01 in a checkerboard, so the fitted
  // plane of each cell is level and every residual is 1 cm.
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
  for (int cx = 4; cx < 10; ++cx) {
    for (int cy = -2; cy < 2; ++cy) {
      for (int k = 0; k < 4; ++k) {
        const float ox = (k & 1) ? 0.75F : 0.25F;
        const float oy = (k & 2) ? 0.75F : 0.25F;
        const float s = (k == 0 || k == 3) ? 1.F : -1.F;
        points.push_back({cx + ox, cy + oy, -1.73F + 0.01F * s});
        ground.push_back(true);
      }
    }
  }
  const std::size_t floor_points = points.size();  // 96
  // A table top 0.75 m above the floor filling cell (12, 0), called ground: 4 points.
  for (int k = 0; k < 4; ++k) {
    points.push_back({12.25F + 0.5F * (k & 1), 0.25F + 0.5F * ((k & 2) >> 1), -0.98F});
    ground.push_back(true);
  }
  // Floor beside the table, not called ground (a method that missed it).
  points.push_back({11.5F, 0.5F, -1.73F});
  ground.push_back(false);
  const GeometryScore g = score_geometry(image_of(points), labels_of(ground));
  EXPECT_EQ(g.ground_points, floor_points + 4);
  // Every cell holds 4 points: with the default min_cell_points (5) none fits a plane.
  GeometryScoreOptions options;
  options.min_cell_points = 4;
  const GeometryScore g4 = score_geometry(image_of(points), labels_of(ground), options);
  // Floor residuals are all 1 cm, the level table top fits its own plane exactly.
  EXPECT_NEAR(g4.plane_noise_rms, 0.01 * std::sqrt(96.0 / 100.0), 1e-6);
  // The table top is 0.75 m above the floor point in the neighbouring cell.
  EXPECT_DOUBLE_EQ(g4.elevated_share, 4.0 / 100.0);
  // The raised table at the far end tilts the one plane through all ground points.
  EXPECT_LT(g4.plane_height, -1.73);
  EXPECT_TRUE(std::isnan(g.plane_noise_rms));  // min_cell_points 5: no cell qualifies
}

TEST(GroundMetrics, PlaneHeightOfALevelFloor) {
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 50; ++i) {
    const float a = 0.4F * static_cast<float>(i);
    points.push_back({8.F * std::cos(a), 8.F * std::sin(a), -1.73F});
  }
  const GeometryScore g = score_geometry(image_of(points), labels_of(std::vector<bool>(50, true)));
  EXPECT_NEAR(g.plane_height, -1.73, 1e-5);
  EXPECT_DOUBLE_EQ(g.elevated_share, 0.0);
}

TEST(GroundTable, SummariesAndTextOutputs) {
  std::vector<FrameGroundScore> frames(4);
  for (std::size_t i = 0; i < 4; ++i) {
    frames[i].frame = i / 2;
    frames[i].method = i % 2 ? "refined" : "lego";
    frames[i].labelled = true;
    frames[i].label.true_positive = 10 * (i + 1);
    frames[i].label.false_positive = i % 2 ? 0 : 10;
    frames[i].label.false_negative = 5;
    finish_scores(frames[i].label);
    frames[i].geometry.ground_points = 100 * (i + 1);
    frames[i].geometry.plane_noise_rms = 0.01 * static_cast<double>(i + 1);
    frames[i].geometry.plane_height = -1.7;
  }
  const auto s = summarize_ground(frames);
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0].method, "lego");
  EXPECT_EQ(s[0].frames, 2U);
  // lego frames: tp 10, fp 10 -> 0.5; tp 30, fp 10 -> 0.75.
  EXPECT_DOUBLE_EQ(s[0].precision, 0.625);
  EXPECT_DOUBLE_EQ(s[0].pooled.precision, 40.0 / 60.0);
  EXPECT_DOUBLE_EQ(s[1].precision, 1.0);
  EXPECT_DOUBLE_EQ(s[0].ground_points, 200.0);
  const std::string md = ground_table_markdown(s);
  EXPECT_NE(md.find("| lego | 2 | 0.6250 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| refined | 2 | 1.0000 |"), std::string::npos) << md;
  const auto json = nlohmann::json::parse(ground_table_json(s, frames));
  EXPECT_EQ(json["methods"][1]["method"], "refined");
  EXPECT_EQ(json["frames"].size(), 4U);
  EXPECT_EQ(json["methods"][0]["elevated_share"], 0.0);
  const std::string csv = ground_table_csv(s);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(ground_frames_csv(frames).find("frame,method,"), 0U);
}

}  // namespace
}  // namespace lidar_slam
