#pragma once
// LOAM curvature features over LeGO-LOAM's segmented cloud (shared/reference/lego_loam.md
// section 4): edges never from ground, flats only from ground.
#include <cstdint>
#include <vector>

#include "lidar_slam/common/voxel_means.h"
#include "lidar_slam/config/frontend_options.h"
#include "lidar_slam/frontend/features.h"
#include "lidar_slam/frontend/range_image.h"
#include "lidar_slam/frontend/segmentation.h"

namespace lidar_slam {

/// Scratch space of extract_features: LeGO-LOAM's per-entry state and the sub-region orders.
struct FeatureBuffers {
  std::vector<float> curvature;
  std::vector<std::uint8_t> picked;
  std::vector<std::int8_t> label;  ///< 2 sharp, 1 less sharp, -1 flat, 0 none
  std::vector<int> edge_order;
  std::vector<int> flat_order;
  std::vector<int> less_flat_row;  ///< one row's less-flat entries, before the voxel grid
  VoxelGrouping<double> grouping;
};

/// scan_period turns per-point times into sweep fractions (FeaturePoint::time).
Features extract_features(const RangeImage& image, const SegmentedCloud& cloud,
                          const FeatureOptions& options, double scan_period);

/// The same into `features`, reusing its storage and `buffers`: a front end that keeps both
/// between scans allocates nothing here once warm.
void extract_features(const RangeImage& image, const SegmentedCloud& cloud,
                      const FeatureOptions& options, double scan_period, Features& features,
                      FeatureBuffers& buffers);

/// Voxel-grid downsampling: one point per occupied voxel at the centroid of its members,
/// voxels on a grid aligned to multiples of the leaf, in pcl::VoxelGrid's index order (z
/// slowest, x fastest), without converting to PCL's point type. The row, column, time and flag of
/// the first member are kept. (The scan clouds of de-skewed mapping go through it.)
FeatureCloud voxel_filter(const FeatureCloud& cloud, double leaf);

/// The cell of a feature point, for turning range-image cells into FeaturePoints.
FeaturePoint make_feature_point(const RangeImage& image, int cell, double scan_period,
                                float curvature, bool ground);

}  // namespace lidar_slam
