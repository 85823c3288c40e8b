#include "lidar_slam/frontend/feature_extraction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace lidar_slam {
namespace {

/// LeGO-LOAM's literal: neighbours more than this many columns apart are not "next to" each
/// other for occlusion tests and pick suppression.
constexpr int kColumnGap = 10;

/// The per-entry state LeGO-LOAM keeps while picking features.
struct Candidates {
  std::vector<float> curvature;
  std::vector<std::uint8_t> picked;
  std::vector<std::int8_t> label;  // 2 sharp, 1 less sharp, -1 flat, 0 none
};

Candidates score(const SegmentedCloud& cloud, const FeatureOptions& options) {
  const auto& pts = cloud.points;
  const int n = static_cast<int>(pts.size());
  Candidates c;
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
  return c;
}

/// After a pick, its neighbours within 5 entries are taken out, up to a column jump.
void suppress_neighbours(const SegmentedCloud& cloud, int index, Candidates& c) {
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
  const double inverse = 1.0 / leaf;
  // One sortable integer per point: voxel indices (z, y, x) offset to be non-negative and
  // packed 21 bits each (pcl::VoxelGrid's order, z slowest), point index as tie-break.
  // The grid is aligned to multiples of the leaf, as in PCL.
  Eigen::Vector3d low = cloud.front().p.cast<double>();
  for (const FeaturePoint& f : cloud) low = low.cwiseMin(f.p.cast<double>());
  low = (low * inverse).array().floor().matrix();
  struct Entry {
    std::uint64_t key;
    std::uint32_t index;
    bool operator<(const Entry& o) const { return key != o.key ? key < o.key : index < o.index; }
  };
  constexpr std::int64_t kMask = (1 << 21) - 1;
  std::vector<Entry> entries(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d q = (cloud[i].p.cast<double>() * inverse).array().floor().matrix() - low;
    const auto ix = static_cast<std::int64_t>(q.x()) & kMask;
    const auto iy = static_cast<std::int64_t>(q.y()) & kMask;
    const auto iz = static_cast<std::int64_t>(q.z()) & kMask;
    entries[i] = {static_cast<std::uint64_t>((iz << 42) | (iy << 21) | ix),
                  static_cast<std::uint32_t>(i)};
  }
  std::sort(entries.begin(), entries.end());
  FeatureCloud out;
  for (std::size_t begin = 0; begin < entries.size();) {
    std::size_t end = begin + 1;
    Eigen::Vector3d sum = cloud[entries[begin].index].p.cast<double>();
    while (end < entries.size() && entries[end].key == entries[begin].key) {
      sum += cloud[entries[end].index].p.cast<double>();
      ++end;
    }
    FeaturePoint f = cloud[entries[begin].index];
    f.p = (sum / static_cast<double>(end - begin)).cast<float>();
    out.push_back(f);
    begin = end;
  }
  return out;
}

Features extract_features(const RangeImage& image, const SegmentedCloud& cloud,
                          const FeatureOptions& options, double scan_period) {
  Features features;
  Candidates c = score(cloud, options);
  const auto& pts = cloud.points;
  auto feature = [&](int index) {
    const SegmentedPoint& s = pts[static_cast<std::size_t>(index)];
    return make_feature_point(image, s.cell, scan_period,
                              c.curvature[static_cast<std::size_t>(index)], s.ground);
  };
  const int regions = options.sub_regions;
  std::vector<int> order;
  FeatureCloud less_flat_row;
  for (int row = 0; row < image.rows; ++row) {
    less_flat_row.clear();
    const int s = cloud.start_ring_index[static_cast<std::size_t>(row)];
    const int e = cloud.end_ring_index[static_cast<std::size_t>(row)];
    for (int j = 0; j < regions; ++j) {
      // C++ integer division as in LeGO-LOAM (rows with few points give sp >= ep).
      const int sp = (s * (regions - j) + e * j) / regions;
      const int ep = (s * (regions - 1 - j) + e * (j + 1)) / regions - 1;
      if (sp >= ep) continue;
      // Entries [sp, ep) sorted by curvature; ep itself stays in place (LeGO's sort quirk).
      order.resize(static_cast<std::size_t>(ep - sp + 1));
      std::iota(order.begin(), order.end(), sp);
      // Ties by position: the order std::stable_sort would give, without its buffer.
      std::sort(order.begin(), order.end() - 1, [&](int a, int b) {
        const float ca = c.curvature[static_cast<std::size_t>(a)];
        const float cb = c.curvature[static_cast<std::size_t>(b)];
        return ca != cb ? ca < cb : a < b;
      });

      int edges = 0;
      for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const int i = *it;
        const auto u = static_cast<std::size_t>(i);
        if (c.picked[u] || !(c.curvature[u] > options.edge_threshold) || pts[u].ground) continue;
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

      int flats = 0;
      for (int i : order) {
        if (options.flat_per_region <= 0) break;
        const auto u = static_cast<std::size_t>(i);
        if (c.picked[u] || !(c.curvature[u] < options.surf_threshold) || !pts[u].ground) continue;
        c.label[u] = -1;
        features.flat.push_back(feature(i));
        ++flats;
        if (flats >= options.flat_per_region) break;
        c.picked[u] = 1;
        suppress_neighbours(cloud, i, c);
      }

      for (int i = sp; i <= ep; ++i) {
        if (c.label[static_cast<std::size_t>(i)] <= 0) less_flat_row.push_back(feature(i));
      }
    }
    const FeatureCloud filtered = voxel_filter(less_flat_row, options.less_flat_leaf);
    features.less_flat.insert(features.less_flat.end(), filtered.begin(), filtered.end());
  }
  for (int cell : cloud.outlier_cells) {
    features.outliers.push_back(make_feature_point(image, cell, scan_period, 0.F, false));
  }
  return features;
}

}  // namespace lidar_slam
