#include "lidar_slam/backend/correspondences.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "lidar_slam/backend/symmetric_eigen3.h"

namespace lidar_slam {
namespace {

/// Mean and covariance of a few map points, in double: world coordinates of hundreds of metres
/// leave floats too few digits for spreads of centimetres.
struct Neighbourhood {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance;  ///< lower triangle only
};

Neighbourhood analyse(const std::vector<Eigen::Vector3f>& points) {
  Neighbourhood n;
  for (const Eigen::Vector3f& p : points) n.centroid += p.cast<double>();
  n.centroid /= static_cast<double>(points.size());
  double xx = 0.0, yx = 0.0, zx = 0.0, yy = 0.0, zy = 0.0, zz = 0.0;
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - n.centroid;
    xx += d.x() * d.x();
    yx += d.y() * d.x();
    zx += d.z() * d.x();
    yy += d.y() * d.y();
    zy += d.z() * d.y();
    zz += d.z() * d.z();
  }
  const double inv = 1.0 / static_cast<double>(points.size());
  n.covariance(0, 0) = xx * inv;
  n.covariance(1, 0) = yx * inv;
  n.covariance(2, 0) = zx * inv;
  n.covariance(1, 1) = yy * inv;
  n.covariance(2, 1) = zy * inv;
  n.covariance(2, 2) = zz * inv;
  return n;
}

}  // namespace

std::vector<LineMatch> match_edges_scan(const FeatureCloud& edges, const Pose6& guess,
                                        FeatureSearches& last, const ScanMatchOptions& options) {
  const FeatureIndex& last_edges = last.index();
  std::vector<LineMatch> matches;
  std::vector<int> idx;
  std::vector<float> sq;
  const PoseTransform to_last(guess);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const FeaturePoint& f = edges[i];
    last.nearest(i, to_last(f.p), idx, sq);
    if (idx.empty() || sq[0] >= options.max_sq_dist) continue;
    const int a = idx[0];
    const int ring = last_edges.row(a);
    int b = -1;
    for (std::size_t k = 1; k < idx.size() && sq[k] < options.max_sq_dist; ++k) {
      const int dr = std::abs(last_edges.row(idx[k]) - ring);
      if (dr > 0 && dr <= options.ring_window) {
        b = idx[k];
        break;
      }
    }
    if (b < 0) continue;
    const Eigen::Vector3d pa = last_edges.point(a).cast<double>();
    const Eigen::Vector3d ab = last_edges.point(b).cast<double>() - pa;
    if (ab.norm() < 1e-6) continue;
    matches.push_back({f.p.cast<double>(), pa, ab.normalized()});
  }
  return matches;
}

std::vector<PlaneMatch> match_planes_scan(const FeatureCloud& flats, const Pose6& guess,
                                          FeatureSearches& last, const ScanMatchOptions& options) {
  const FeatureIndex& last_surfaces = last.index();
  std::vector<PlaneMatch> matches;
  std::vector<int> idx;
  std::vector<float> sq;
  const PoseTransform to_last(guess);
  for (std::size_t i = 0; i < flats.size(); ++i) {
    const FeaturePoint& f = flats[i];
    last.nearest(i, to_last(f.p), idx, sq);
    if (idx.empty() || sq[0] >= options.max_sq_dist) continue;
    const int a = idx[0];
    const int ring = last_surfaces.row(a);
    int b = -1;
    int c = -1;
    for (std::size_t k = 1; k < idx.size() && sq[k] < options.max_sq_dist; ++k) {
      const int dr = std::abs(last_surfaces.row(idx[k]) - ring);
      if (dr == 0 && b < 0) b = idx[k];
      if (dr > 0 && dr <= options.ring_window && c < 0) c = idx[k];
    }
    if (b < 0 || c < 0) continue;
    const Eigen::Vector3d pa = last_surfaces.point(a).cast<double>();
    const Eigen::Vector3d n = (last_surfaces.point(b).cast<double>() - pa)
                                  .cross(last_surfaces.point(c).cast<double>() - pa);
    if (n.norm() < 1e-9) continue;  // collinear: no plane
    const Eigen::Vector3d normal = n.normalized();
    matches.push_back({f.p.cast<double>(), normal, -normal.dot(pa)});
  }
  return matches;
}

std::optional<LineMatch> fit_edge(const Eigen::Vector3f& point,
                                  const std::vector<Eigen::Vector3f>& neighbours,
                                  const MapMatchOptions& options) {
  const Neighbourhood n = analyse(neighbours);
  const std::optional<ExtremeEigenpair> axis = largest_eigenpair(n.covariance);
  if (!axis || axis->values[2] <= options.line_ratio * axis->values[1]) return std::nullopt;
  return LineMatch{point.cast<double>(), n.centroid, axis->vector};
}

bool near_line(const LineMatch& line, const Eigen::Vector3f& world,
               const MapMatchOptions& options) {
  return options.max_line_distance <= 0.0 ||
         (world.cast<double>() - line.on_line).cross(line.direction).norm() <=
             options.max_line_distance;
}

std::optional<PlaneMatch> fit_plane(const Eigen::Vector3f& point,
                                    const std::vector<Eigen::Vector3f>& neighbours,
                                    const MapMatchOptions& options) {
  // A PCA fit rather than LOAM's n.x = -1 least squares, which breaks down for planes that
  // pass near the map origin.
  const Neighbourhood n = analyse(neighbours);
  const std::optional<ExtremeEigenpair> axis = smallest_eigenpair(n.covariance);
  // No normal (points all alike, or spread equally in every direction), or a line.
  if (!axis || axis->values[1] < options.min_plane_spread * axis->values[2]) return std::nullopt;
  const Eigen::Vector3d& normal = axis->vector;
  const double offset = -normal.dot(n.centroid);
  for (const Eigen::Vector3f& m : neighbours) {
    if (std::abs(normal.dot(m.cast<double>()) + offset) > options.plane_tolerance) {
      return std::nullopt;
    }
  }
  return PlaneMatch{point.cast<double>(), normal, offset};
}

}  // namespace lidar_slam
