#pragma once
// Portable random numbers for the simulator. std::normal_distribution is
// implementation-defined, so the same seed could give other noise on another standard
// library; the draws here depend only on std::mt19937_64, whose output the standard fixes.
#include <cstdint>
#include <random>

namespace lidar_slam::sim {

/// SplitMix64 finaliser: turns (seed, stream id) pairs into well-spread engine seeds, so each
/// frame and the GPS log get their own independent stream.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal by Box-Muller (the second value of each pair is kept for the next call).
  double normal();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace lidar_slam::sim
