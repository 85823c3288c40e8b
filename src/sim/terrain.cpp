#include "lidar_slam/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/labels.h"

namespace lidar_slam::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr std::size_t kMaxNodes = 16'000'000;  // 64 MB of heights; bounds the grid area

std::uint32_t surface_id(const std::string& surface) {
  if (surface == "road") return label_id::kRoad;
  if (surface == "sidewalk") return label_id::kSidewalk;
  // Indoor floors are ground but neither road nor terrain.
  if (surface == "floor") return label_id::kOtherGround;
  return label_id::kTerrain;
}

}  // namespace

double procedural_height(const TerrainSpec& spec, double x, double y) {
  double h = spec.height;
  for (const SlopeSpec& s : spec.slopes) {
    const double along =
        x * std::cos(s.direction_deg * kDeg) + y * std::sin(s.direction_deg * kDeg);
    h += s.gradient * std::clamp(along - s.start, 0.0, s.length);
  }
  for (const WaveSpec& w : spec.waves) {
    const double along =
        x * std::cos(w.direction_deg * kDeg) + y * std::sin(w.direction_deg * kDeg);
    h += w.amplitude * std::sin(2.0 * M_PI * along / w.wavelength + w.phase_deg * kDeg);
  }
  return h;
}

Terrain::Terrain(const TerrainSpec& spec, const Path& path, double margin) {
  base_ = spec.height;
  cell_ = spec.cell;
  flat_ = spec.slopes.empty() && spec.waves.empty();
  const bool has_road = spec.road_width > 0.0;
  if (flat_ && !has_road) {
    label_ids_ = {surface_id(spec.surface)};
    min_h_ = max_h_ = base_;
    return;
  }
  // Grid over the path's bounding box plus the margin the sensor can see.
  Eigen::Vector2d lo = path.at(0.0).xy, hi = lo;
  const double step = 0.5;
  for (double s = 0.0; s <= path.length() + step; s += step) {
    const Eigen::Vector2d p = path.at(s).xy;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= margin;
  hi.array() += margin;
  nx_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)) + 1;
  ny_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)) + 1;
  if (static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) > kMaxNodes) {
    throw_input_error("", -1,
                      "terrain grid of " + std::to_string(nx_) + " x " + std::to_string(ny_) +
                          " nodes is too large; raise terrain.cell or shorten the path");
  }
  x0_ = lo.x();
  y0_ = lo.y();
  const std::size_t nodes = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

  if (!flat_) {
    heights_.resize(nodes);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        heights_[static_cast<std::size_t>(j) * nx_ + i] =
            static_cast<float>(procedural_height(spec, x0_ + i * cell_, y0_ + j * cell_));
      }
    }
    const auto [mn, mx] = std::minmax_element(heights_.begin(), heights_.end());
    min_h_ = *mn;
    max_h_ = *mx;
    // Inside a cell the bilinear gradient is bounded by the largest edge differences.
    double gx = 0.0, gy = 0.0;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
        if (i + 1 < nx_) gx = std::max(gx, std::abs(double(heights_[k + 1]) - heights_[k]));
        if (j + 1 < ny_) gy = std::max(gy, std::abs(double(heights_[k + nx_]) - heights_[k]));
      }
    }
    max_gradient_ = std::hypot(gx, gy) / cell_;
    // Highest node of each block of kBlock x kBlock cells (its border nodes included): a
    // bilinear cell never rises above its corners.
    nbx_ = (nx_ - 2) / kBlock + 1;
    nby_ = (ny_ - 2) / kBlock + 1;
    block_max_.assign(static_cast<std::size_t>(nbx_) * nby_,
                      -std::numeric_limits<float>::infinity());
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const float h = heights_[static_cast<std::size_t>(j) * nx_ + i];
        // A node borders the blocks on both sides of a block edge.
        for (int bj : {std::min(j / kBlock, nby_ - 1), std::max(j - 1, 0) / kBlock}) {
          for (int bi : {std::min(i / kBlock, nbx_ - 1), std::max(i - 1, 0) / kBlock}) {
            float& slot = block_max_[static_cast<std::size_t>(bj) * nbx_ + bi];
            slot = std::max(slot, h);
          }
        }
      }
    }
    constexpr int kRatio = kSuper / kBlock;
    nsx_ = (nbx_ - 1) / kRatio + 1;
    nsy_ = (nby_ - 1) / kRatio + 1;
    super_max_.assign(static_cast<std::size_t>(nsx_) * nsy_,
                      -std::numeric_limits<float>::infinity());
    for (int bj = 0; bj < nby_; ++bj) {
      for (int bi = 0; bi < nbx_; ++bi) {
        float& slot = super_max_[static_cast<std::size_t>(bj / kRatio) * nsx_ + bi / kRatio];
        slot = std::max(slot, block_max_[static_cast<std::size_t>(bj) * nbx_ + bi]);
      }
    }
  } else {
    min_h_ = max_h_ = base_;
  }

  // Surface classes: rasterise the distance to the path from samples along it.
  label_ids_ = {surface_id(spec.surface), label_id::kRoad, label_id::kSidewalk};
  labels_.assign(nodes, 0);
  if (has_road) {
    const double road = spec.road_width / 2.0;
    const double outer = road + spec.sidewalk_width;
    std::vector<float> dist(nodes, std::numeric_limits<float>::infinity());
    const int reach = static_cast<int>(std::ceil(outer / cell_)) + 1;
    const double sample = std::min(0.25, cell_ / 2.0);
    for (double s = 0.0; s <= path.length() + sample; s += sample) {
      const Eigen::Vector2d p = path.at(s).xy;
      const int ci = static_cast<int>(std::floor((p.x() - x0_) / cell_));
      const int cj = static_cast<int>(std::floor((p.y() - y0_) / cell_));
      for (int j = std::max(0, cj - reach); j <= std::min(ny_ - 1, cj + reach); ++j) {
        for (int i = std::max(0, ci - reach); i <= std::min(nx_ - 1, ci + reach); ++i) {
          // Cell centre distance.
          const double d =
              std::hypot(x0_ + (i + 0.5) * cell_ - p.x(), y0_ + (j + 0.5) * cell_ - p.y());
          float& slot = dist[static_cast<std::size_t>(j) * nx_ + i];
          slot = std::min(slot, static_cast<float>(d));
        }
      }
    }
    for (std::size_t k = 0; k < nodes; ++k) {
      if (dist[k] <= road) {
        labels_[k] = 1;
      } else if (dist[k] <= outer) {
        labels_[k] = 2;
      }
    }
  }
}

double Terrain::grid_height(double x, double y) const {
  const double u = std::clamp((x - x0_) / cell_, 0.0, nx_ - 1.000001);
  const double v = std::clamp((y - y0_) / cell_, 0.0, ny_ - 1.000001);
  const int i = static_cast<int>(u);
  const int j = static_cast<int>(v);
  const double fx = u - i, fy = v - j;
  const float* row = heights_.data() + static_cast<std::size_t>(j) * nx_ + i;
  const double h00 = row[0], h10 = row[1], h01 = row[nx_], h11 = row[nx_ + 1];
  return (h00 * (1.0 - fx) + h10 * fx) * (1.0 - fy) + (h01 * (1.0 - fx) + h11 * fx) * fy;
}

double Terrain::height(double x, double y) const { return flat_ ? base_ : grid_height(x, y); }

std::size_t Terrain::cell_index(double x, double y) const {
  const int i = std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, ny_ - 1);
  return static_cast<std::size_t>(j) * nx_ + i;
}

std::uint32_t Terrain::label(double x, double y) const {
  if (labels_.empty()) return label_ids_[0];
  return label_ids_[labels_[cell_index(x, y)]];
}

double Terrain::cell_root(int i, int j, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          double ta, double tb) const {
  // Along the ray, the cell's bilinear height is a quadratic in t, so the gap
  // f(s) = z - h at s = t - ta is c0 + c1 s + c2 s^2 and its first root is exact.
  const float* row = heights_.data() + static_cast<std::size_t>(j) * nx_ + i;
  const double h00 = row[0], h10 = row[1], h01 = row[nx_], h11 = row[nx_ + 1];
  const double a = h10 - h00, b = h01 - h00, e = h00 - h10 - h01 + h11;
  const double ua = (o.x() + ta * d.x() - x0_) / cell_ - i;
  const double va = (o.y() + ta * d.y() - y0_) / cell_ - j;
  const double du = d.x() / cell_, dv = d.y() / cell_;
  const double c0 = o.z() + ta * d.z() - (h00 + a * ua + b * va + e * ua * va);
  if (c0 <= 0.0) return ta;
  const double c1 = d.z() - (a * du + b * dv + e * (ua * dv + va * du));
  const double c2 = -e * du * dv;
  const double span = tb - ta;
  double root = -1.0;
  if (std::abs(c2) < 1e-12) {
    if (c1 < 0.0) root = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) return -1.0;
    // Stable pair of roots; keep the smallest non-negative one.
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    const double r1 = q / c2, r2 = q != 0.0 ? c0 / q : r1;
    const double lo = std::min(r1, r2), hi = std::max(r1, r2);
    root = lo >= 0.0 ? lo : hi;
  }
  return (root >= 0.0 && root <= span) ? ta + root : -1.0;
}

double Terrain::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max) const {
  if (flat_) {
    if (d.z() >= -1e-12) return -1.0;
    const double t = (base_ - o.z()) / d.z();
    return (t > 0.0 && t <= t_max) ? t : -1.0;
  }
  // Walk the cells the ray crosses, solving each exactly; whole blocks of cells whose
  // highest node lies below the ray over the block are skipped in one step.
  const double gx0 = (o.x() - x0_) / cell_, gy0 = (o.y() - y0_) / cell_;
  const double gdx = d.x() / cell_, gdy = d.y() / cell_;
  double t_lo = 0.0, t_hi = t_max;
  auto clip = [&](double g0, double gd, double extent) {
    if (std::abs(gd) < 1e-15) {
      if (g0 < 0.0 || g0 > extent) t_hi = -1.0;
      return;
    }
    double a = (0.0 - g0) / gd, b = (extent - g0) / gd;
    if (a > b) std::swap(a, b);
    t_lo = std::max(t_lo, a);
    t_hi = std::min(t_hi, b);
  };
  clip(gx0, gdx, nx_ - 1.0);
  clip(gy0, gdy, ny_ - 1.0);
  if (t_lo > 0.0 || t_lo >= t_hi) return -1.0;           // starts off the grid, or no overlap
  if (o.z() - height(o.x(), o.y()) <= 0.0) return -1.0;  // starts below the ground
  auto z_at = [&](double t) { return o.z() + t * d.z(); };
  if (std::min(z_at(t_lo), z_at(t_hi)) > max_h_) return -1.0;

  // Exit parameter of the ray from the integer interval [k, k + size) along one axis.
  const double inv_x = gdx != 0.0 ? 1.0 / gdx : 0.0, inv_y = gdy != 0.0 ? 1.0 / gdy : 0.0;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  auto exit_x = [&](int k, int size) {
    return gdx > 0.0 ? (k + size - gx0) * inv_x : gdx < 0.0 ? (k - gx0) * inv_x : kNever;
  };
  auto exit_y = [&](int k, int size) {
    return gdy > 0.0 ? (k + size - gy0) * inv_y : gdy < 0.0 ? (k - gy0) * inv_y : kNever;
  };
  constexpr double kNudge = 1e-9;  // metres; moves t across a cell border
  const int step_i = gdx > 0.0 ? 1 : -1, step_j = gdy > 0.0 ? 1 : -1;
  const double cell_tx = std::abs(inv_x), cell_ty = std::abs(inv_y);
  double t = t_lo;
  while (t < t_hi) {
    const int i = std::clamp(static_cast<int>(std::floor(gx0 + (t + kNudge) * gdx)), 0, nx_ - 2);
    const int j = std::clamp(static_cast<int>(std::floor(gy0 + (t + kNudge) * gdy)), 0, ny_ - 2);
    // Coarse level first: a whole super block below the ray is one step.
    const int si = i / kSuper, sj = j / kSuper;
    const double t_super =
        std::min({exit_x(si * kSuper, kSuper), exit_y(sj * kSuper, kSuper), t_hi});
    if (std::min(z_at(t), z_at(t_super)) > super_max_[static_cast<std::size_t>(sj) * nsx_ + si]) {
      t = std::max(t_super, t + kNudge);
      continue;
    }
    const int bi = i / kBlock, bj = j / kBlock;
    const double t_block =
        std::min({exit_x(bi * kBlock, kBlock), exit_y(bj * kBlock, kBlock), t_super});
    if (std::min(z_at(t), z_at(t_block)) > block_max_[static_cast<std::size_t>(bj) * nbx_ + bi]) {
      t = std::max(t_block, t + kNudge);
      continue;
    }
    // Cell by cell (Amanatides-Woo stepping) inside the block.
    int ci = i, cj = j;
    double tx = exit_x(ci, 1), ty = exit_y(cj, 1);
    while (true) {
      const double t_cell = std::min({tx, ty, t_block});
      const float* row = heights_.data() + static_cast<std::size_t>(cj) * nx_ + ci;
      const double top = std::max(std::max(row[0], row[1]), std::max(row[nx_], row[nx_ + 1]));
      if (std::min(z_at(t), z_at(t_cell)) <= top) {
        const double hit = cell_root(ci, cj, o, d, t, t_cell);
        if (hit >= 0.0) return hit;
      }
      if (t_cell >= t_block) break;
      if (tx <= ty) {
        ci += step_i;
        t = tx;
        tx += cell_tx;
      } else {
        cj += step_j;
        t = ty;
        ty += cell_ty;
      }
      if (ci < 0 || cj < 0 || ci > nx_ - 2 || cj > ny_ - 2) return -1.0;
    }
    t = std::max(t_block, t + kNudge);
  }
  return -1.0;
}

double lowest_ground(const Terrain& terrain, double x, double y, double half_l, double half_w,
                     double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  double low = terrain.height(x, y);
  for (double a : {-1.0, 1.0}) {
    for (double b : {-1.0, 1.0}) {
      const double lx = a * half_l, ly = b * half_w;
      low = std::min(low, terrain.height(x + c * lx - s * ly, y + s * lx + c * ly));
    }
  }
  return low;
}

}  // namespace lidar_slam::sim
