#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "frontend/synthetic_scene.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/feature_extraction.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/frontend/segmentation.h"

namespace lidar_slam {
namespace {

/// An image whose valid cells are given; every point 10 m straight out along its beam.
RangeImage image_with(int rows, int cols, const std::vector<int>& cells, float range = 10.F) {
  RangeImage image;
  image.rows = rows;
  image.cols = cols;
  image.range.assign(static_cast<std::size_t>(rows * cols), std::numeric_limits<float>::infinity());
  image.point.assign(image.range.size(), Eigen::Vector3f::Constant(NAN));
  image.time.assign(image.range.size(), NAN);
  image.source_index.assign(image.range.size(), -1);
  for (int r = 0; r < rows; ++r) image.row_elevation_deg.push_back(-15.0 + 2.0 * r);
  for (int cell : cells) {
    image.range[static_cast<std::size_t>(cell)] = range;
    image.point[static_cast<std::size_t>(cell)] = {range, 0.F, 0.F};
  }
  return image;
}

GroundLabels no_ground(const RangeImage& image) {
  GroundLabels g;
  g.rows = image.rows;
  g.cols = image.cols;
  for (std::size_t c = 0; c < image.range.size(); ++c) {
    g.cells.push_back(image.valid(static_cast<int>(c)) ? GroundLabel::kNonGround
                                                       : GroundLabel::kNoReturn);
  }
  return g;
}

TEST(Segmentation, SegmentSizeAndRowRulesOfLego) {
  const int rows = 16, cols = 100;
  std::vector<int> cells;
  // A 3-row x 2-column patch (6 cells, 3 rows): kept as a small segment.
  for (int r = 10; r < 13; ++r)
    for (int c = 10; c < 12; ++c) cells.push_back(r * cols + c);
  // A 1-row strip of 8 cells: too few rows and under 30 cells -> outliers.
  for (int c = 40; c < 48; ++c) cells.push_back(12 * cols + c);
  // A 1-row strip of 30 cells across the column seam: large, kept, one segment.
  for (int c = 85; c < 115; ++c) cells.push_back(14 * cols + c % cols);
  const RangeImage image = image_with(rows, cols, cells);
  SegmentationOptions options;
  const SegmentedCloud s = segment_image(image, no_ground(image), options, 7);
  const int patch = s.labels[static_cast<std::size_t>(10 * cols + 10)];
  const int strip = s.labels[static_cast<std::size_t>(14 * cols + 90)];
  EXPECT_GT(patch, 0);
  EXPECT_GT(strip, 0);
  EXPECT_NE(patch, strip);
  for (int c = 85; c < 115; ++c)
    EXPECT_EQ(s.labels[static_cast<std::size_t>(14 * cols + c % cols)], strip);
  for (int c = 40; c < 48; ++c) {
    EXPECT_EQ(s.labels[static_cast<std::size_t>(12 * cols + c)], segment_label::kOutlier);
  }
  // Outliers above ground_scan_index in every 5th column are kept for the map.
  EXPECT_EQ(s.outlier_cells, (std::vector<int>{12 * cols + 40, 12 * cols + 45}));
  EXPECT_EQ(s.points.size(), 6U + 30U);
  // Row bookkeeping: start = count before the row + 4, end = count after the row - 6.
  EXPECT_EQ(s.start_ring_index[11], 2 - 1 + 5);
  EXPECT_EQ(s.end_ring_index[14], 36 - 1 - 5);
}

TEST(Segmentation, BetaAngleSplitsADepthJump) {
  // Two cells side by side at 10 m and 20 m: beta is tiny, they are not joined.
  const int cols = 1800;
  RangeImage image = image_with(16, cols, {5 * cols + 100, 5 * cols + 101});
  image.range[static_cast<std::size_t>(5 * cols + 101)] = 20.F;
  const SegmentedCloud s = segment_image(image, no_ground(image), SegmentationOptions{}, 7);
  EXPECT_EQ(s.labels[static_cast<std::size_t>(5 * cols + 100)], segment_label::kOutlier);
  EXPECT_EQ(s.labels[static_cast<std::size_t>(5 * cols + 101)], segment_label::kOutlier);
  // Equal ranges give beta = 90 - alpha / 2 > 60 deg: joined (still too small to keep).
  SegmentationOptions one;
  one.valid_point_num = 2;
  one.valid_line_num = 1;
  image.range[static_cast<std::size_t>(5 * cols + 101)] = 10.F;
  const SegmentedCloud joined = segment_image(image, no_ground(image), one, 7);
  EXPECT_GT(joined.labels[static_cast<std::size_t>(5 * cols + 100)], 0);
  EXPECT_EQ(joined.labels[static_cast<std::size_t>(5 * cols + 100)],
            joined.labels[static_cast<std::size_t>(5 * cols + 101)]);
}

TEST(Segmentation, GroundIsThinnedToEveryFifthColumnAndTheSeam) {
  const int rows = 2, cols = 100;
  std::vector<int> cells;
  for (int c = 0; c < cols; ++c) cells.push_back(c);
  const RangeImage image = image_with(rows, cols, cells);
  GroundLabels g = no_ground(image);
  for (int c = 0; c < cols; ++c) g.cells[static_cast<std::size_t>(c)] = GroundLabel::kGround;
  const SegmentedCloud s = segment_image(image, g, SegmentationOptions{}, 7);
  std::vector<int> kept;
  for (const SegmentedPoint& p : s.points) {
    EXPECT_TRUE(p.ground);
    kept.push_back(p.col);
  }
  std::vector<int> expected;
  for (int c = 0; c < cols; ++c) {
    if (c % 5 == 0 || c <= 5 || c >= cols - 5) expected.push_back(c);
  }
  EXPECT_EQ(kept, expected);
}

TEST(VoxelFilter, CentroidPerVoxelInIndexOrder) {
  FeatureCloud cloud(4);
  cloud[0].p = {0.05F, 0.05F, 0.F};
  cloud[1].p = {0.15F, 0.15F, 0.F};  // same 0.2 m voxel as [0]
  cloud[2].p = {0.25F, 0.F, 0.F};    // next voxel in x
  cloud[3].p = {0.F, 0.F, -0.1F};    // lower z voxel: first in (z, y, x) order
  cloud[1].row = 7;
  const FeatureCloud out = voxel_filter(cloud, 0.2);
  ASSERT_EQ(out.size(), 3U);
  EXPECT_TRUE(out[0].p.isApprox(cloud[3].p));
  EXPECT_TRUE(out[1].p.isApprox(Eigen::Vector3f(0.1F, 0.1F, 0.F)));
  EXPECT_EQ(out[1].row, 0);  // the first member's bookkeeping
  EXPECT_TRUE(out[2].p.isApprox(cloud[2].p));
}

TEST(Features, FloorAndBoxSceneFollowsLoamRules) {
  Config config;
  config.sensor = test::vlp16();
  config.sensor.mount.z = 0.7;
  test::Scene scene;
  scene.boxes.push_back({{6.F, -1.F, 0.F}, {8.F, 1.F, 2.F}});
  scene.boxes.push_back({{-4.F, 3.F, 0.F}, {-3.F, 4.F, 2.F}});
  const Scan scan = test::simulate(config.sensor, scene).scan;
  for (const std::string method : {"lego", "refined", "gpf"}) {
    const FrontEndResult r = FrontEnd(config, method).process(scan);
    const Features& f = r.features;
    ASSERT_FALSE(f.sharp.empty()) << method;
    ASSERT_FALSE(f.flat.empty()) << method;
    // Box corners are the only edges; flats lie on the floor.
    for (const FeaturePoint& p : f.sharp) {
      EXPECT_FALSE(p.ground);
      EXPECT_GT(p.curvature, config.features.edge_threshold);
      EXPECT_EQ(r.ground.cells[static_cast<std::size_t>(p.row * r.image.cols + p.col)],
                GroundLabel::kNonGround);
    }
    for (const FeaturePoint& p : f.flat) {
      EXPECT_TRUE(p.ground);
      EXPECT_LT(std::abs(p.p.z()), 0.2F);  // the floor (gpf: or a box within 0.2 m of it)
      EXPECT_LT(p.curvature, config.features.surf_threshold);
    }
    // Per sub-region at most 2 sharp, 20 less sharp and 4 flat.
    EXPECT_LE(f.sharp.size(), 16U * 6U * 2U);
    EXPECT_LE(f.less_sharp.size(), 16U * 6U * 20U);
    EXPECT_LE(f.flat.size(), 16U * 6U * 4U);
    std::set<std::pair<int, int>> less_sharp;
    for (const FeaturePoint& p : f.less_sharp) less_sharp.insert({p.row, p.col});
    for (const FeaturePoint& p : f.sharp) EXPECT_TRUE(less_sharp.count({p.row, p.col}));
    EXPECT_FALSE(f.less_flat.empty());
    // Deterministic: the same scan gives the same features.
    const FrontEndResult again = FrontEnd(config, method).process(scan);
    ASSERT_EQ(again.features.less_flat.size(), f.less_flat.size());
    for (std::size_t i = 0; i < f.less_flat.size(); ++i) {
      EXPECT_EQ(again.features.less_flat[i].p, f.less_flat[i].p);
    }
  }
}

}  // namespace
}  // namespace lidar_slam
