#pragma once
// The map correspondences of one scan cloud through the associations of a scan-to-map solve.
//
// Between associations the estimate moves by millimetres (measured on the simulated campus:
// median 13 mm after the first solve, 2.3 mm after the second), far less than the spacing of
// map points. So each point's search keeps a few more neighbours than the k it needs, and a
// bound within which no other map point lies. At the next association the point ranks those
// candidates again from where it now is; when the k-th of them is nearer than any map point
// left out could be (the bound less the point's move), they are exactly the k nearest, and
// no search is needed. When they come out in the same order as before, the line or plane is
// kept too; otherwise it is fitted again from them. Either way the result is, bit for bit,
// what a new search would give (tests/backend/test_cloud_matcher.cpp; over a whole run,
// SearchReuse in tests/app/test_simulated_drift.cpp against `mapping.reuse_searches: false`).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/nearest_ranking.h"
#include "lidar_slam/backend/pose6.h"
#include "lidar_slam/backend/voxel_neighbours.h"

namespace lidar_slam {

template <class Match>
class CloudMatcher {
 public:
  /// fit_edge or fit_plane.
  using Fit = std::optional<Match> (*)(const Eigen::Vector3f& point,
                                       const std::vector<Eigen::Vector3f>& neighbours,
                                       const MapMatchOptions& options);
  /// A test of a found match at the point's current place (near_line), or null for none.
  using Gate = bool (*)(const Match& match, const Eigen::Vector3f& world,
                        const MapMatchOptions& options);

  /// Candidates kept beyond the k needed. With three, 94 % of the rankings on the simulated
  /// campus hold (56,000 of 1,010,000 fall back to a search).
  static constexpr int kExtra = 3;

  /// Starts a new solve: nothing found yet. `reuse` false searches every point at every
  /// association (the reference the reuse must equal). The buffers keep their capacity, so
  /// a matcher kept from frame to frame allocates nothing (per-frame buffers of this size
  /// cost a tenth of the run in page faults, measured on the simulated campus).
  void reset(Fit fit, Gate gate, const MapMatchOptions& options, bool reuse) {
    fit_ = fit;
    gate_ = gate;
    options_ = options;
    reuse_ = reuse;
    k_ = static_cast<std::size_t>(std::max(options.neighbours, 1));
    stride_ = k_ + kExtra;
    gate_sq_ = static_cast<float>(options.max_sq_dist);
    kept_.clear();
    searches_ = 0;
  }

  /// The matches of `points` (vehicle frame) at `pose`. Within a solve the cloud must keep its
  /// points, in order (de-skew may move them a little); a cloud of another size starts afresh.
  const std::vector<Match>& match(const std::vector<Eigen::Vector3f>& points, const Pose6& pose,
                                  const VoxelNeighbours& map) {
    if (points.size() != kept_.size()) {
      kept_.assign(points.size(), Kept{});
      candidates_.resize(points.size() * stride_);
      orders_.resize(points.size() * stride_);
      chosen_.resize(points.size() * k_);
    }
    matches_.clear();
    const PoseTransform to_world(pose);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3f world = to_world(points[i]);
      if (!(reuse_ && rank_again(i, points[i], world))) search(i, points[i], world, map);
      std::optional<Match>& found = kept_[i].found;
      if (!found) continue;
      found->point = points[i].cast<double>();
      if (gate_ == nullptr || gate_(*found, world, options_)) matches_.push_back(*found);
    }
    return matches_;
  }

  /// Map searches since reset (the rest of the associations ranked kept candidates).
  long searches() const { return searches_; }

 private:
  struct Kept {
    Eigen::Vector3f searched_at = Eigen::Vector3f::Zero();
    float bound = -1.0F;      ///< no map point outside the candidates is nearer searched_at;
                              ///< -1 before the first search
    std::uint32_t count = 0;  ///< candidates kept
    std::optional<Match> found;
  };

  void search(std::size_t i, const Eigen::Vector3f& point, const Eigen::Vector3f& world,
              const VoxelNeighbours& map) {
    ++searches_;
    map.nearest(world, static_cast<int>(k_), kExtra, near_);
    Kept& kept = kept_[i];
    kept.searched_at = world;
    kept.bound = std::sqrt(near_.next_sq);
    kept.count = static_cast<std::uint32_t>(near_.points.size());
    std::copy(near_.points.begin(), near_.points.end(), candidates_.begin() + i * stride_);
    std::copy(near_.orders.begin(), near_.orders.end(), orders_.begin() + i * stride_);
    if (near_.points.size() < k_ || near_.sq_dists[k_ - 1] >= options_.max_sq_dist) {
      kept.found.reset();
      std::fill_n(chosen_.begin() + i * k_, k_, kNone);  // nothing to compare with later
      return;
    }
    std::copy_n(near_.orders.begin(), k_, chosen_.begin() + i * k_);
    neighbours_.assign(near_.points.begin(), near_.points.begin() + k_);
    kept.found = fit_(point, neighbours_, options_);
  }

  /// Finds point i's k nearest among its kept candidates, if they provably are its k nearest
  /// in the map (or provably fewer than k map points lie inside its gate), and updates its
  /// match to what a search would give. False: search.
  bool rank_again(std::size_t i, const Eigen::Vector3f& point, const Eigen::Vector3f& world) {
    Kept& kept = kept_[i];
    if (kept.bound < 0.0F) return false;
    // Either the k-th candidate is provably the k-th nearest, or every map point within the
    // gate is a candidate (the map searches a margin beyond the gate, LocalMap): then fewer
    // than k candidates within the gate means no match, as a search would find.
    const float moved = (world - kept.searched_at).norm();
    const bool gate_covered = still_nearest(gate_sq_, moved, kept.bound);
    if (!gate_covered && kept.count < k_) return false;  // nothing to rank that could decide
    // Ranked by key alone, 8 bytes: a key-and-slot pair built on the stack and copied as one
    // 16-byte load stalled on store forwarding, a third of this function's time (perf). The
    // slot of a ranked candidate is found again from its order, only when it is refitted.
    ranked_.clear();
    const Eigen::Vector3f* c = candidates_.data() + i * stride_;
    const std::uint32_t* o = orders_.data() + i * stride_;
    for (std::uint32_t j = 0; j < kept.count; ++j) {
      insert_best(ranked_, RankKey(squared_distance(c[j], world), o[j]), k_);
    }
    if (!gate_covered && !still_nearest(ranked_.back().sq(), moved, kept.bound)) return false;
    std::uint32_t* chosen = chosen_.data() + i * k_;
    if (ranked_.size() < k_ || ranked_.back().sq() >= options_.max_sq_dist) {  // past the gate
      kept.found.reset();
      std::fill_n(chosen, k_, kNone);
      return true;
    }
    bool same = true;
    for (std::size_t j = 0; j < k_; ++j) same = same && chosen[j] == ranked_[j].order();
    if (same) return true;  // the same points in the same order: the same fit
    neighbours_.clear();
    for (std::size_t j = 0; j < k_; ++j) {
      chosen[j] = ranked_[j].order();
      // Orders are unique in the map, so the kept candidate with this one is the point.
      neighbours_.push_back(c[std::find(o, o + kept.count, chosen[j]) - o]);
    }
    kept.found = fit_(point, neighbours_, options_);
    return true;
  }

  static constexpr std::uint32_t kNone = ~std::uint32_t{0};  ///< no neighbours chosen

  Fit fit_ = nullptr;
  Gate gate_ = nullptr;
  MapMatchOptions options_;
  bool reuse_ = true;
  std::size_t k_ = 1, stride_ = 1 + kExtra;
  float gate_sq_ = 1.0F;  ///< options_.max_sq_dist
  long searches_ = 0;
  std::vector<Kept> kept_;
  std::vector<Eigen::Vector3f> candidates_;  ///< stride_ a point: its last search's candidates
  std::vector<std::uint32_t> orders_;        ///< their map insertion orders
  std::vector<std::uint32_t> chosen_;        ///< k_ a point: the orders its match was fitted to
  std::vector<RankKey> ranked_;
  std::vector<Eigen::Vector3f> neighbours_;
  VoxelNeighbours::Neighbours near_;
  std::vector<Match> matches_;
};

}  // namespace lidar_slam
