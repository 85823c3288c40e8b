#pragma once
// Options of the front end: ground extraction, segmentation and LOAM features.
// Defaults follow LeGO-LOAM (shared/reference/lego_loam.md sections 2-4) and the paper.
#include <string>

#include "lidar_slam/config/field.h"

namespace lidar_slam {

/// LeGO-LOAM's ground rule (reference section 2).
struct LegoGroundOptions {
  int ground_scan_index = 7;            ///< pairs (i, i+1) tested for i < this; VLP-16: 7
  double sensor_mount_angle_deg = 0.0;  ///< constant subtracted from the pair angle
  double slope_threshold_deg = 10.0;    ///< |angle - mount angle| <= this is ground
};

template <class V>
void visit(V& v, LegoGroundOptions& o) {
  v.field("ground_scan_index", o.ground_scan_index, "highest row that can be ground", 0.0, 511.0);
  v.field("sensor_mount_angle_deg", o.sensor_mount_angle_deg, "offset subtracted from the angle",
          -90.0, 90.0);
  v.field("slope_threshold_deg", o.slope_threshold_deg, "max angle between vertical neighbours",
          0.0, 90.0);
}

/// The paper's BFS ground clustering (paper sections III-A and V-A).
struct RefinedGroundOptions {
  double seed_row_fraction = 0.25;    ///< lowest fraction of rows whose cells are seeds
  double angle_threshold_deg = 10.0;  ///< max vertical angle between joined neighbours
  int min_cluster_size = 100;         ///< clusters with more points than this are ground
  /// Same-row neighbours further apart than this in height are not joined: a ring stepping
  /// from the floor onto a table top or a kerb sees a small slope over a long gap.
  double max_height_step = 0.05;  ///< metres
  /// Vertical neighbours further apart in height than this are not joined: at grazing angles
  /// the next ring can land many metres on, where a wall looks flat across the gap.
  double max_row_step = 0.5;  ///< metres
  /// A cell whose upper neighbour (next row, same column) rises from it more steeply than this
  /// is the foot of a wall, never ground: the lowest centimetres of a wall are level with the
  /// floor, so only the beam above tells them apart.
  double wall_angle_deg = 45.0;
};

template <class V>
void visit(V& v, RefinedGroundOptions& o) {
  v.field("seed_row_fraction", o.seed_row_fraction, "lowest fraction of rows used as seeds", 0.0,
          1.0);
  v.field("angle_threshold_deg", o.angle_threshold_deg, "max vertical angle between neighbours",
          0.0, 90.0);
  v.field("min_cluster_size", o.min_cluster_size, "clusters larger than this are ground", 0.0, 1e7);
  v.field("max_height_step", o.max_height_step, "metres, max height step between same-row cells",
          0.0, 10.0);
  v.field("max_row_step", o.max_row_step, "metres, max height step between vertical neighbours",
          0.0, 100.0);
  v.field("wall_angle_deg", o.wall_angle_deg, "a steeper rise to the cell above is a wall's foot",
          0.0, 90.0);
}

/// Zermas et al. 2017 ground plane fitting (reference section 7).
struct GpfGroundOptions {
  int segments = 3;                 ///< slices along x
  int iterations = 3;               ///< plane refits per slice
  int num_lpr = 20;                 ///< points averaged for the lowest point representative
  double seed_threshold = 0.4;      ///< metres above the LPR that seed the first fit
  double distance_threshold = 0.2;  ///< metres from the plane that count as ground
  double sensor_height = 1.73;      ///< metres; points below -1.5 x this are dropped as reflections
};

template <class V>
void visit(V& v, GpfGroundOptions& o) {
  v.field("segments", o.segments, "slices along x", 1.0, 64.0);
  v.field("iterations", o.iterations, "plane refits", 1.0, 100.0);
  v.field("num_lpr", o.num_lpr, "points in the lowest point representative", 1.0, 1e6);
  v.field("seed_threshold", o.seed_threshold, "metres above the LPR", 0.0, 10.0);
  v.field("distance_threshold", o.distance_threshold, "metres from the plane", 0.0, 10.0);
  v.field("sensor_height", o.sensor_height, "metres above ground", 0.0, 100.0);
}

struct GroundOptions {
  std::string method = "refined";  ///< lego | refined | gpf
  LegoGroundOptions lego;
  RefinedGroundOptions refined;
  GpfGroundOptions gpf;
};

template <class V>
void visit(V& v, GroundOptions& o) {
  v.field("method", o.method, "lego | refined | gpf");
  v.section("lego", o.lego, "LeGO-LOAM ground rule");
  v.section("refined", o.refined, "the paper's BFS ground clustering");
  v.section("gpf", o.gpf, "ground plane fitting (Zermas et al. 2017)");
}

/// LeGO-LOAM point segmentation (reference section 3).
struct SegmentationOptions {
  double theta_deg = 60.0;      ///< join threshold on the beta angle
  int valid_point_num = 5;      ///< minimum size of a small segment
  int valid_line_num = 3;       ///< minimum rows spanned by a small segment
  int large_segment_size = 30;  ///< segments this large are kept whatever their rows
};

template <class V>
void visit(V& v, SegmentationOptions& o) {
  v.field("theta_deg", o.theta_deg, "join threshold on beta", 0.0, 90.0);
  v.field("valid_point_num", o.valid_point_num, "min points of a small segment", 1.0, 1e6);
  v.field("valid_line_num", o.valid_line_num, "min rows of a small segment", 1.0, 512.0);
  v.field("large_segment_size", o.large_segment_size, "always-kept segment size", 1.0, 1e7);
}

/// LOAM curvature features (reference section 4).
struct FeatureOptions {
  double edge_threshold = 0.1;  ///< curvature above this can be an edge
  double surf_threshold = 0.1;  ///< curvature below this can be a flat
  int sub_regions = 6;          ///< per row
  int sharp_per_region = 2;
  int less_sharp_per_region = 20;
  int flat_per_region = 4;
  double less_flat_leaf = 0.2;  ///< metres, voxel leaf of the less-flat cloud
  double occlusion_gap = 0.3;   ///< metres
  double parallel_beam_ratio = 0.02;
};

template <class V>
void visit(V& v, FeatureOptions& o) {
  v.field("edge_threshold", o.edge_threshold, "curvature above this can be an edge", 0.0, 1e9);
  v.field("surf_threshold", o.surf_threshold, "curvature below this can be a flat", 0.0, 1e9);
  v.field("sub_regions", o.sub_regions, "sub-regions per row", 1.0, 64.0);
  v.field("sharp_per_region", o.sharp_per_region, "sharp edges per sub-region", 0.0, 1000.0);
  v.field("less_sharp_per_region", o.less_sharp_per_region, "less-sharp edges per sub-region", 0.0,
          1000.0);
  v.field("flat_per_region", o.flat_per_region, "flat points per sub-region", 0.0, 1000.0);
  v.field("less_flat_leaf", o.less_flat_leaf, "metres", 0.0, 10.0);
  v.field("occlusion_gap", o.occlusion_gap, "metres", 0.0, 10.0);
  v.field("parallel_beam_ratio", o.parallel_beam_ratio, "fraction of range", 0.0, 1.0);
}

}  // namespace lidar_slam
