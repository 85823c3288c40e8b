#include "lidar_slam/frontend/feature_extraction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "lidar_slam/common/voxel_means.h"

namespace lidar_slam {
namespace {

/// LeGO-LOAM's literal: neighbours more than this many columns apart are not "next to" each
/// other for occlusion tests and pick suppression.
constexpr int kColumnGap = 10;

/// LeGO-LOAM's per-entry state: curvature, and which entries cannot be picked.
void score(const SegmentedCloud& cloud, const FeatureOptions& options, FeatureBuffers& c) {
  const auto& pts = cloud.points;
  const int n = static_cast<int>(pts.size());
  c.curvature.assign(pts.size(), 0.F);
  // Entries without a full window are never features (LeGO leaves them stale).
  c.picked.assign(pts.size(), 1);
  c.label.assign(pts.size(), 0);
  for (int i = 5; i < n - 5; ++i) {
    float sum = -10.F * pts[static_cast<std::size_t>(i)].range;
    for (int k = 1; k <= 5; ++k) {
      sum +=
          pts[static_cast<std::size_t>(i - k)].range + pts[static_cast<std::size_t>(i + k)].range;
    }
    c.curvature[static_cast<std::size_t>(i)] = sum * sum;
    c.picked[static_cast<std::size_t>(i)] = 0;
  }
  const auto gap = static_cast<float>(options.occlusion_gap);
  const auto ratio = static_cast<float>(options.parallel_beam_ratio);
  for (int i = 5; i < n - 6; ++i) {
    const float d1 = pts[static_cast<std::size_t>(i)].range;
    const float d2 = pts[static_cast<std::size_t>(i + 1)].range;
    const int column_diff =
        std::abs(pts[static_cast<std::size_t>(i + 1)].col - pts[static_cast<std::size_t>(i)].col);
    if (column_diff < kColumnGap) {
      // The farther side of a depth jump is occluded: its points are not stable features.
      if (d1 - d2 > gap) {
        for (int k = i - 5; k <= i; ++k) c.picked[static_cast<std::size_t>(k)] = 1;
      } else if (d2 - d1 > gap) {
        for (int k = i + 1; k <= i + 6; ++k) c.picked[static_cast<std::size_t>(k)] = 1;
      }
    }
    const float diff1 = std::abs(pts[static_cast<std::size_t>(i - 1)].range - d1);
    const float diff2 = std::abs(d2 - d1);
    // Surfaces nearly parallel to the beam.
    if (diff1 > ratio * d1 && diff2 > ratio * d1) c.picked[static_cast<std::size_t>(i)] = 1;
  }
}

/// After a pick, its neighbours within 5 entries are taken out, up to a column jump.
void suppress_neighbours(const SegmentedCloud& cloud, int index, FeatureBuffers& c) {
  const auto& pts = cloud.points;
  const int n = static_cast<int>(pts.size());
  for (int l = 1; l <= 5 && index + l < n; ++l) {
    if (std::abs(pts[static_cast<std::size_t>(index + l)].col -
                 pts[static_cast<std::size_t>(index + l - 1)].col) > kColumnGap) {
      break;
    }
    c.picked[static_cast<std::size_t>(index + l)] = 1;
  }
  for (int l = -1; l >= -5 && index + l >= 0; --l) {
    if (std::abs(pts[static_cast<std::size_t>(index + l)].col -
                 pts[static_cast<std::size_t>(index + l + 1)].col) > kColumnGap) {
      break;
    }
    c.picked[static_cast<std::size_t>(index + l)] = 1;
  }
}

/// LeGO-LOAM sorts a sub-region's entries [sp, ep) by curvature (ep itself stays last, its
/// sort quirk) and walks that order backwards for edges and forwards for flats, skipping
/// entries that cannot be picked. Only the entries that can be are ordered here: non-ground
/// above the edge threshold, in LeGO's backward order, and ground below the surface
/// threshold, in its forward order. Curvature ties go by position, as std::stable_sort would.
void order_region(const SegmentedCloud& cloud, const FeatureBuffers& c,
                  const FeatureOptions& options, int sp, int ep, std::vector<int>& edges,
                  std::vector<int>& flats) {
  const auto& pts = cloud.points;
  auto is_edge = [&](int i) {
    const auto u = static_cast<std::size_t>(i);
    return !pts[u].ground && c.curvature[u] > options.edge_threshold;
  };
  auto is_flat = [&](int i) {
    const auto u = static_cast<std::size_t>(i);
    return pts[u].ground && c.curvature[u] < options.surf_threshold;
  };
  edges.clear();
  flats.clear();
  for (int i = sp; i < ep; ++i) {
    if (is_edge(i)) edges.push_back(i);
    if (is_flat(i)) flats.push_back(i);
  }
  auto curvature_then_position = [&](int a, int b) {
    const float ca = c.curvature[static_cast<std::size_t>(a)];
    const float cb = c.curvature[static_cast<std::size_t>(b)];
    return ca != cb ? ca < cb : a < b;
  };
  std::sort(edges.begin(), edges.end(),
            [&](int a, int b) { return curvature_then_position(b, a); });
  std::sort(flats.begin(), flats.end(), curvature_then_position);
  // The unsorted last entry comes first walking backwards, last walking forwards.
  if (is_edge(ep)) edges.insert(edges.begin(), ep);
  if (is_flat(ep)) flats.push_back(ep);
}

/// The voxel means of a row's less-flat entries (`entries`, indices into the cloud), appended
/// to `out`, each with the bookkeeping of its voxel's first member. Feature points are made
/// only for those members, not for the two in three entries a voxel absorbs. The voxels come
/// in the order their first members have along the row, not in pcl::VoxelGrid's (z, y, x)
/// order that LeGO-LOAM's cloud has: nothing downstream depends on the order but float
/// rounding, and the sort per row was a tenth of feature extraction (the drifts of the
/// regression gate moved by at most 0.006 %).
template <class MakeFeature>
void append_voxel_means(const RangeImage& image, const SegmentedCloud& cloud,
                        const std::vector<int>& entries, double leaf, MakeFeature feature,
                        VoxelGrouping<double>& grouping, FeatureCloud& out) {
  if (leaf <= 0.0) {
    for (const int i : entries) out.push_back(feature(i));
    return;
  }
  grouping.group(entries.size(), leaf, [&](std::size_t j) -> const Eigen::Vector3f& {
    const int i = entries[j];
    return image.point[static_cast<std::size_t>(cloud.points[static_cast<std::size_t>(i)].cell)];
  });
  for (const auto& v : grouping.voxels()) {
    out.push_back(feature(entries[v.head]));
    out.back().p = v.mean();
  }
}

/// LeGO's edge picks of one sub-region, in `order` (most curved first): the first
/// sharp_per_region are sharp and less sharp, up to less_sharp_per_region less sharp.
template <class MakeFeature>
void pick_edges(const SegmentedCloud& cloud, const FeatureOptions& options,
                const std::vector<int>& order, const MakeFeature& feature, FeatureBuffers& c,
                Features& features) {
  int edges = 0;
  for (const int i : order) {
    const auto u = static_cast<std::size_t>(i);
    if (c.picked[u]) continue;
    ++edges;
    if (edges <= options.sharp_per_region) {
      c.label[u] = 2;
      features.sharp.push_back(feature(i));
      features.less_sharp.push_back(feature(i));
    } else if (edges <= options.less_sharp_per_region) {
      c.label[u] = 1;
      features.less_sharp.push_back(feature(i));
    } else {
      break;
    }
    c.picked[u] = 1;
    suppress_neighbours(cloud, i, c);
  }
}

/// LeGO's flat picks of one sub-region, in `order` (least curved first); the last one is not
/// suppressed (LeGO's quirk).
template <class MakeFeature>
void pick_flats(const SegmentedCloud& cloud, const FeatureOptions& options,
                const std::vector<int>& order, const MakeFeature& feature, FeatureBuffers& c,
                Features& features) {
  int flats = 0;
  for (const int i : order) {
    if (options.flat_per_region <= 0) break;
    const auto u = static_cast<std::size_t>(i);
    if (c.picked[u]) continue;
    c.label[u] = -1;
    features.flat.push_back(feature(i));
    ++flats;
    if (flats >= options.flat_per_region) break;
    c.picked[u] = 1;
    suppress_neighbours(cloud, i, c);
  }
}

}  // namespace

FeaturePoint make_feature_point(const RangeImage& image, int cell, double scan_period,
                                float curvature, bool ground) {
  FeaturePoint f;
  const auto c = static_cast<std::size_t>(cell);
  f.p = image.point[c];
  f.row = cell / image.cols;
  f.col = cell % image.cols;
  const float t = image.time[c];
  if (std::isfinite(t) && scan_period > 0.0) {
    f.time = std::clamp(static_cast<float>(t / scan_period), 0.F, std::nextafter(1.F, 0.F));
  }
  f.curvature = curvature;
  f.ground = ground;
  return f;
}

FeatureCloud voxel_filter(const FeatureCloud& cloud, double leaf) {
  if (leaf <= 0.0 || cloud.empty()) return cloud;
  return voxel_means<double>(
      cloud, leaf, [](const FeaturePoint& f) -> const Eigen::Vector3f& { return f.p; },
      [](FeaturePoint& f, const Eigen::Vector3f& mean) { f.p = mean; });
}

Features extract_features(const RangeImage& image, const SegmentedCloud& cloud,
                          const FeatureOptions& options, double scan_period) {
  Features features;
  FeatureBuffers buffers;
  extract_features(image, cloud, options, scan_period, features, buffers);
  return features;
}

void extract_features(const RangeImage& image, const SegmentedCloud& cloud,
                      const FeatureOptions& options, double scan_period, Features& features,
                      FeatureBuffers& c) {
  for (FeatureCloud* f : {&features.sharp, &features.less_sharp, &features.flat,
                          &features.less_flat, &features.outliers}) {
    f->clear();
  }
  score(cloud, options, c);
  const auto& pts = cloud.points;
  auto feature = [&](int index) {
    const SegmentedPoint& s = pts[static_cast<std::size_t>(index)];
    return make_feature_point(image, s.cell, scan_period,
                              c.curvature[static_cast<std::size_t>(index)], s.ground);
  };
  const int regions = options.sub_regions;
  std::vector<int>& edge_order = c.edge_order;
  std::vector<int>& flat_order = c.flat_order;
  std::vector<int>& less_flat_row = c.less_flat_row;
  for (int row = 0; row < image.rows; ++row) {
    less_flat_row.clear();
    const int s = cloud.start_ring_index[static_cast<std::size_t>(row)];
    const int e = cloud.end_ring_index[static_cast<std::size_t>(row)];
    for (int j = 0; j < regions; ++j) {
      // C++ integer division as in LeGO-LOAM (rows with few points give sp >= ep).
      const int sp = (s * (regions - j) + e * j) / regions;
      const int ep = (s * (regions - 1 - j) + e * (j + 1)) / regions - 1;
      if (sp >= ep) continue;
      order_region(cloud, c, options, sp, ep, edge_order, flat_order);

      pick_edges(cloud, options, edge_order, feature, c, features);
      pick_flats(cloud, options, flat_order, feature, c, features);
      for (int i = sp; i <= ep; ++i) {
        if (c.label[static_cast<std::size_t>(i)] <= 0) less_flat_row.push_back(i);
      }
    }
    append_voxel_means(image, cloud, less_flat_row, options.less_flat_leaf, feature, c.grouping,
                       features.less_flat);
  }
  for (int cell : cloud.outlier_cells) {
    features.outliers.push_back(make_feature_point(image, cell, scan_period, 0.F, false));
  }
}

}  // namespace lidar_slam
