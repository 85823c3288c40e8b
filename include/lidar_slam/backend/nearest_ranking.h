#pragma once
// What the k-nearest searches and the re-ranking of kept candidates share (VoxelNeighbours,
// CloudMatcher, FeatureSearches): one distance, one way of keeping the best few in order,
// and one test of when kept candidates provably are still the nearest.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace lidar_slam {

/// The squared distance every search and ranking uses, summed in this order (FLANN's
/// L2_Simple sums (a - b) the same way), so a ranking gets the search's floats.
inline float squared_distance(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// A candidate's rank, (squared distance, insertion order) compared lexicographically, as one
/// integer: the bits of a non-negative float order as its value, so one 64-bit comparison
/// replaces two float and integer ones (the ranking's inner loop). Squared distances are
/// never negative (-0 cannot arise: squares are +0 or more).
class RankKey {
 public:
  RankKey() = default;
  RankKey(float sq, std::uint32_t order) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &sq, sizeof bits);
    key_ = (static_cast<std::uint64_t>(bits) << 32) | order;
  }
  float sq() const {
    const auto bits = static_cast<std::uint32_t>(key_ >> 32);
    float f = 0.0F;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  std::uint32_t order() const { return static_cast<std::uint32_t>(key_); }
  bool operator<(const RankKey& o) const { return key_ < o.key_; }

 private:
  std::uint64_t key_ = 0;
};

/// Inserts c into `best` (sorted by T's operator<) if it is among the `limit` best so far.
/// The lists are short (5 to 15), so insertion beats a heap.
template <class T>
void insert_best(std::vector<T>& best, const T& c, std::size_t limit) {
  if (best.size() == limit && !(c < best.back())) return;
  if (best.size() < limit) best.push_back(c);
  std::size_t at = best.size() - 1;
  for (; at > 0 && c < best[at - 1]; --at) best[at] = best[at - 1];
  best[at] = c;
}

/// Whether candidates kept from a search are still a point's nearest: the farthest one it
/// needs lies at sqrt(needed_sq) from where the point is now, `moved` from where it searched,
/// and no point left out lay nearer than `bound` to that place, so none lies nearer than
/// bound - moved now (triangle inequality). 10 um cover float rounding.
inline bool still_nearest(float needed_sq, float moved, float bound) {
  return std::sqrt(needed_sq) + moved + 1e-5F < bound;
}

}  // namespace lidar_slam
