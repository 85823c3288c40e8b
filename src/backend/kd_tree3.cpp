#include "lidar_slam/backend/kd_tree3.h"

#include <algorithm>
#include <limits>

#include "lidar_slam/backend/nearest_ranking.h"

namespace lidar_slam {
namespace {

/// Records per leaf: a leaf's scan is a few cache lines, and the tree stays shallow.
constexpr std::uint32_t kLeafSize = 8;
/// Every split leaves at least a quarter of its records on each side (a skewed middle split
/// falls back to the median), so the depth is at most log(n / 8) / log(4 / 3): 67 for 2^32
/// points. A search stacks at most one node per level.
constexpr int kMaxDepth = 96;

}  // namespace

KdTree3::KdTree3(const std::vector<Eigen::Vector3f>& points) {
  records_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    records_.push_back({p.x(), p.y(), p.z(), static_cast<std::uint32_t>(i)});
  }
  if (records_.empty()) return;
  nodes_.reserve(2 * (records_.size() / kLeafSize + 1));
  scratch_.resize(records_.size());
  build(0, static_cast<std::uint32_t>(records_.size()));
  scratch_ = {};
}

std::uint32_t KdTree3::build(std::uint32_t begin, std::uint32_t end) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({0.F, -1, begin, end});
  const std::uint32_t n = end - begin;
  if (n <= kLeafSize) return id;
  Record* first = records_.data() + begin;
  Record* last = records_.data() + end;
  Eigen::Array3f lo = Eigen::Array3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Array3f hi = -lo;
  for (const Record* r = first; r != last; ++r) {
    const Eigen::Array3f p(r->x, r->y, r->z);
    lo = lo.min(p);
    hi = hi.max(p);
  }
  int dim = 0;
  const float extent = (hi - lo).maxCoeff(&dim);
  if (!(extent > 0.F)) return id;  // one point, repeated: one leaf, however many
  const auto coordinate = [dim](const Record& r) { return dim == 0 ? r.x : dim == 1 ? r.y : r.z; };
  // Points below `at` first, branch-free through the scratch buffer: which side a point goes
  // is a coin toss, and std::partition's mispredicted branch was most of the build.
  const auto partition = [&](float at) {
    std::uint32_t below = 0, above = n;
    for (const Record* r = first; r != last; ++r) {
      const bool goes_left = coordinate(*r) < at;
      scratch_[goes_left ? below : above - 1] = *r;
      below += goes_left ? 1 : 0;
      above -= goes_left ? 0 : 1;
    }
    std::copy(scratch_.begin(), scratch_.begin() + n, first);
    return below;
  };
  const auto skewed = [n](std::uint32_t below) { return below < n / 4 || below > n - n / 4; };
  // FLANN's rule: split the widest side of the box in the middle.
  float split = lo[dim] + 0.5F * extent;
  std::uint32_t left = partition(split);
  if (skewed(left)) {
    // Unbalanced (points crowd near the sensor): at the median of a sample of the node...
    constexpr std::uint32_t kSamples = 31;
    float sample[kSamples];
    const std::uint32_t m = std::min(n, kSamples);
    for (std::uint32_t j = 0; j < m; ++j) {
      sample[j] = coordinate(first[static_cast<std::uint64_t>(j) * n / m]);
    }
    std::nth_element(sample, sample + m / 2, sample + m);
    split = sample[m / 2];
    left = partition(split);
  }
  if (skewed(left)) {
    // ...and failing that at the exact median, which bounds the depth.
    left = n / 2;
    std::nth_element(first, first + left, last, [&](const Record& a, const Record& b) {
      return coordinate(a) < coordinate(b);
    });
    split = coordinate(first[left]);
  }
  build(begin, begin + left);  // the left child is node id + 1
  const std::uint32_t right_child = build(begin + left, end);
  nodes_[id] = {split, dim, right_child, 0};
  return id;
}

void KdTree3::nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
                      std::vector<float>& sq_dists) const {
  indices.clear();
  sq_dists.clear();
  if (records_.empty() || k <= 0) return;
  const std::size_t wanted = std::min(static_cast<std::size_t>(k), records_.size());
  thread_local std::vector<RankKey> best;
  best.clear();
  float worst = std::numeric_limits<float>::infinity();
  // A subtree is skipped when its region lies farther than the k-th best. Its bound is the
  // distance to the splitting planes crossed to reach it: every point beyond a plane lies at
  // least that far along its axis, and the float squared distance is at least the float
  // square of that (rounding is monotonic). Equal distances are not skipped, so a tie with a
  // lower index is still found.
  struct Pending {
    std::uint32_t node;
    float bound_sq;
  };
  Pending stack[kMaxDepth];
  int top = 0;
  stack[top++] = {0, 0.F};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.bound_sq > worst) continue;
    std::uint32_t n = pending.node;
    while (nodes_[n].dim >= 0) {
      const Node& node = nodes_[n];
      const float diff = q[node.dim] - node.split;
      const float bound_sq = std::max(pending.bound_sq, diff * diff);
      const std::uint32_t left = n + 1;
      const std::uint32_t right = node.begin_or_right;
      if (bound_sq <= worst) stack[top++] = {diff < 0.F ? right : left, bound_sq};
      n = diff < 0.F ? left : right;
    }
    const Node& leaf = nodes_[n];
    for (std::uint32_t i = leaf.begin_or_right; i < leaf.end; ++i) {
      const Record& r = records_[i];
      const float sq = squared_distance(q, Eigen::Vector3f(r.x, r.y, r.z));
      if (sq > worst) continue;
      insert_best(best, RankKey(sq, r.index), wanted);
      if (best.size() == wanted) worst = best.back().sq();
    }
  }
  for (const RankKey& b : best) {
    indices.push_back(static_cast<int>(b.order()));
    sq_dists.push_back(b.sq());
  }
}

}  // namespace lidar_slam
