#include "lidar_slam/backend/voxel_neighbours.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "lidar_slam/common/floor_index.h"

namespace lidar_slam {
namespace {

// Voxel indices packed 21 bits per axis: +-2^20 voxels, i.e. +-10 km at the smallest leaf.
constexpr double kMinLeaf = 0.01;
constexpr std::int64_t kHalfRange = 1 << 20;
constexpr std::uint64_t kMask = (1U << 21) - 1;

std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v + kHalfRange) & kMask; };
  return u(x) | (u(y) << 21) | (u(z) << 42);
}

/// floor(v * inverse) without the library call (six a query, six a point inserted).
std::int64_t voxel(float v, double inverse) {
  return floor_index(static_cast<double>(v) * inverse);
}

/// The first pass's share of the radius (VoxelNeighbours::nearest). Measured on the simulated
/// campus, 200 frames: half the radius needed the second pass for 63 % of the surface and
/// 77 % of the ground queries; 0.65 of it, 30 % and 27 %, for 12 % fewer cell lookups and
/// entries scanned (0.55 and 0.75 ran as fast as 0.65).
constexpr double kFirstPass = 0.65;

/// The best candidates so far, nearest first: their keys and, in a parallel array, their
/// points. Two arrays of 8-byte entries rather than one of key-and-pointer pairs: a pair
/// written as two 8-byte stores and shifted on the next insertion as one 16-byte load stalls
/// on store forwarding.
struct Best {
  std::vector<RankKey> keys;
  std::vector<const Eigen::Vector3f*> points;
  std::size_t size = 0;

  void reset(std::size_t limit) {
    if (keys.size() < limit) {
      keys.resize(limit);
      points.resize(limit);
    }
    size = 0;
  }
  /// insert_best's rule on the two arrays.
  void insert(RankKey key, const Eigen::Vector3f* p, std::size_t limit) {
    if (size == limit && !(key < keys[size - 1])) return;
    if (size < limit) ++size;
    std::size_t at = size - 1;
    for (; at > 0 && key < keys[at - 1]; --at) {
      keys[at] = keys[at - 1];
      points[at] = points[at - 1];
    }
    keys[at] = key;
    points[at] = p;
  }
};

}  // namespace

namespace {

/// A point of a cell within the ball: its squared distance and index in the cell.
struct Inside {
  float sq;
  std::uint32_t index;
};

// The ball test reads a cell's entries as records of four floats, x y z and the order's bits
// (VoxelNeighbours::Entry); entry k's coordinates are f[4k], f[4k + 1], f[4k + 2]. Each
// version below computes squared_distance's floats (the same operations in the same order,
// none fused), so which one runs changes nothing but the time.

/// Entries [i, n) one at a time, appending those within the ball at inside[m]; returns the
/// new count. Branch-free: a branch per point mispredicted often enough to cost most of a
/// query.
std::size_t ball_scalar(const float* f, std::size_t i, std::size_t n, const Eigen::Vector3f& q,
                        float max_sq, Inside* inside, std::size_t m) {
  for (; i < n; ++i) {
    const float sq = squared_distance(Eigen::Vector3f(f[4 * i], f[4 * i + 1], f[4 * i + 2]), q);
    inside[m] = {sq, static_cast<std::uint32_t>(i)};
    m += sq <= max_sq ? 1 : 0;
  }
  return m;
}

#if defined(__SSE2__)
/// Four entries at a time (SSE2, which every x86-64 has): their 16 bytes transposed into x,
/// y, z (and order) lanes. Entries from `i`, groups of four while they last; returns the
/// index it stopped at and updates m. (Eight at a time with AVX2, chosen at run time, was
/// slower: bench_local_map's BM_NearestVoxel 0.69 against 0.64 ms, cells being short.)
std::size_t ball_sse2(const float* f, std::size_t i, std::size_t n, const Eigen::Vector3f& q,
                      float max_sq, Inside* inside, std::size_t& m) {
  const __m128 qx = _mm_set1_ps(q.x()), qy = _mm_set1_ps(q.y()), qz = _mm_set1_ps(q.z());
  const __m128 limit = _mm_set1_ps(max_sq);
  alignas(16) float lanes[4];
  for (; i + 4 <= n; i += 4) {
    const float* g = f + 4 * i;
    __m128 x = _mm_loadu_ps(g), y = _mm_loadu_ps(g + 4), z = _mm_loadu_ps(g + 8),
           o = _mm_loadu_ps(g + 12);
    _MM_TRANSPOSE4_PS(x, y, z, o);
    const __m128 dx = _mm_sub_ps(x, qx), dy = _mm_sub_ps(y, qy), dz = _mm_sub_ps(z, qz);
    const __m128 d =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const int hit = _mm_movemask_ps(_mm_cmple_ps(d, limit));
    if (hit == 0) continue;  // most groups: a few points in a hundred lie in the ball
    _mm_store_ps(lanes, d);
    for (int j = 0; j < 4; ++j) {
      inside[m] = {lanes[j], static_cast<std::uint32_t>(i) + static_cast<std::uint32_t>(j)};
      m += static_cast<std::size_t>((hit >> j) & 1);
    }
  }
  return i;
}
#endif

/// Asks for the first cache line of a cell's entries ahead of its scan (more lines were no
/// faster: a cell holds about a dozen 16-byte entries on the simulated campus).
inline void prefetch(const void* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// Writes the points of `n` entries within sqrt(max_sq) of q to `inside` (room for n);
/// returns how many.
std::size_t within(const float* f, std::size_t n, const Eigen::Vector3f& q, float max_sq,
                   Inside* inside) {
  std::size_t m = 0;
  std::size_t i = 0;
#if defined(__SSE2__)
  i = ball_sse2(f, i, n, q, max_sq, inside, m);
#endif
  return ball_scalar(f, i, n, q, max_sq, inside, m);
}

}  // namespace

VoxelNeighbours::VoxelNeighbours(double leaf, double radius)
    : leaf_(std::max(leaf, kMinLeaf)),
      radius_(radius),
      inv_leaf_(1.0 / leaf_),
      inv_cell_(0.5 / radius) {}

std::uint64_t VoxelNeighbours::cell_key(const Eigen::Vector3f& p) const {
  return pack(voxel(p.x(), inv_cell_), voxel(p.y(), inv_cell_), voxel(p.z(), inv_cell_));
}

std::uint64_t VoxelNeighbours::leaf_key(const Eigen::Vector3f& p) const {
  return pack(voxel(p.x(), inv_leaf_), voxel(p.y(), inv_leaf_), voxel(p.z(), inv_leaf_));
}

void VoxelNeighbours::erase_from_cell(const Owner& held) {
  std::vector<Entry>* found = cells_.find(held.cell);
  if (found == nullptr) return;
  std::vector<Entry>& entries = *found;
  const auto e = std::find_if(entries.begin(), entries.end(),
                              [&held](const Entry& x) { return x.p == held.p; });
  if (e == entries.end()) return;
  entries.erase(e);  // keeps the order of the others: results stay deterministic
  --size_;
  if (entries.empty()) cells_.erase(held.cell);
}

void VoxelNeighbours::insert(const std::vector<Eigen::Vector3f>& points, int owner) {
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const std::uint64_t cell = cell_key(p);
    Owner& held = leaves_[leaf_key(p)];
    if (held.keyframe == owner) continue;           // this keyframe already has the voxel
    if (held.keyframe >= 0) erase_from_cell(held);  // the newer view replaces the older
    held = {owner, cell, p};
    cells_[cell].push_back({p, next_order_++});
    ++size_;
  }
}

void VoxelNeighbours::remove(const std::vector<Eigen::Vector3f>& points, int owner) {
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const std::uint64_t leaf = leaf_key(p);
    Owner* held = leaves_.find(leaf);
    if (held == nullptr || held->keyframe != owner) continue;
    erase_from_cell(*held);
    leaves_.erase(leaf);
  }
}

void VoxelNeighbours::nearest(const Eigen::Vector3f& q, int k, std::vector<Eigen::Vector3f>& points,
                              std::vector<float>& sq_dists) const {
  thread_local Neighbours found;
  nearest(q, k, 0, found);
  points = found.points;
  sq_dists = found.sq_dists;
}

void VoxelNeighbours::nearest(const Eigen::Vector3f& query, int k, int extra,
                              Neighbours& out) const {
  out.next_sq = 0.0F;
  if (k <= 0 || !query.allFinite() || size_ == 0) {
    out.points.clear();
    out.sq_dists.clear();
    out.orders.clear();
    return;
  }
  // The k + extra + 1 best so far, sorted (the last one only bounds next_sq).
  thread_local Best best;
  thread_local std::vector<Inside> inside;  // one cell's points within the ball
  static_assert(sizeof(Entry) == 4 * sizeof(float), "within() reads entries as four floats");
  const auto wanted = static_cast<std::size_t>(k);
  const std::size_t returned = wanted + static_cast<std::size_t>(std::max(extra, 0));
  const std::size_t limit = returned + 1;
  float searched_sq = 0.0F;
  const Eigen::Vector3f q = query;  // a local: `inside` might alias the caller's point
  // Most queries find their k neighbours well inside the radius (a 10-point ground patch
  // spans about 0.7 m of a 2.1 m radius), so a smaller ball is searched first: it overlaps
  // fewer cells than the full one's four to eight. When k points lie within it they
  // are exactly the k nearest (and what is not returned lies beyond the best returned, or
  // beyond that smaller radius); otherwise the full radius is searched again. The first pass
  // then ranked every point within its radius (fewer than k), so the second ranks only those
  // beyond it.
  best.reset(limit);
  float ranked_sq = -1.0F;  // points this near are ranked already
  for (const double radius : {kFirstPass * radius_, radius_}) {
    const auto max_sq = static_cast<float>(radius * radius);
    searched_sq = max_sq;
    const auto r = static_cast<float>(radius);
    const Eigen::Vector3f lo = q.array() - r, hi = q.array() + r;
    const std::int64_t x0 = voxel(lo.x(), inv_cell_), x1 = voxel(hi.x(), inv_cell_);
    const std::int64_t y0 = voxel(lo.y(), inv_cell_), y1 = voxel(hi.y(), inv_cell_);
    const std::int64_t z0 = voxel(lo.z(), inv_cell_), z1 = voxel(hi.z(), inv_cell_);
    // The cells are looked up first and their entries prefetched, then scanned: a query's
    // cells are mostly cold, and one cell's misses then overlap the next one's lookup.
    constexpr std::size_t kBatch = 8;  // a cube of the radius overlaps at most 8 cells
    const std::vector<Entry>* batch[kBatch];
    std::size_t batched = 0;
    const auto scan = [&] {
      for (std::size_t b = 0; b < batched; ++b) {
        // Which points lie in the ball first (a few in a hundred), then only those ranked.
        const std::size_t n = batch[b]->size();
        if (inside.size() < n) inside.resize(n);
        const Entry* entries = batch[b]->data();
        const std::size_t m =
            within(reinterpret_cast<const float*>(entries), n, q, max_sq, inside.data());
        for (std::size_t j = 0; j < m; ++j) {
          if (inside[j].sq <= ranked_sq) continue;
          const Entry& e = entries[inside[j].index];
          best.insert(RankKey(inside[j].sq, e.order), &e.p, limit);
        }
      }
      batched = 0;
    };
    for (std::int64_t x = x0; x <= x1; ++x) {
      for (std::int64_t y = y0; y <= y1; ++y) {
        for (std::int64_t z = z0; z <= z1; ++z) {
          const std::vector<Entry>* cell = cells_.find(pack(x, y, z));
          if (cell == nullptr) continue;
          prefetch(cell->data());
          batch[batched++] = cell;
          if (batched == kBatch) scan();
        }
      }
    }
    scan();
    if (best.size >= wanted) break;
    ranked_sq = max_sq;
  }
  const std::size_t found = std::min(best.size, returned);
  out.points.resize(found);
  out.sq_dists.resize(found);
  out.orders.resize(found);
  for (std::size_t i = 0; i < found; ++i) {
    out.points[i] = *best.points[i];
    out.sq_dists[i] = best.keys[i].sq();
    out.orders[i] = best.keys[i].order();
  }
  out.next_sq = best.size == limit ? best.keys[limit - 1].sq() : searched_sq;
}

}  // namespace lidar_slam
