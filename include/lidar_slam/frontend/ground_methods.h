#pragma once
// The three ground extractors behind GroundExtractor. Use make_ground_extractor; the classes
// are visible so tests and benchmarks can name them.
#include "lidar_slam/frontend/ground_extractor.h"

namespace lidar_slam {

/// LeGO-LOAM's rule (shared/reference/lego_loam.md section 2), quirks included: vertical
/// pairs (i, i+1) for i < ground_scan_index, both cells ground when the pair's slope is within
/// the threshold of sensor_mount_angle_deg, and the lower cell reset when either is empty.
class LegoGroundExtractor final : public GroundExtractor {
 public:
  explicit LegoGroundExtractor(const LegoGroundOptions& options) : options_(options) {}
  std::string name() const override { return "lego"; }
  GroundLabels extract(const RangeImage& image) const override;

 private:
  LegoGroundOptions options_;
};

/// The paper's breadth-first ground clustering (section III-A); the choices the paper leaves
/// open are documented in docs/ALGORITHMS.md.
class RefinedGroundExtractor final : public GroundExtractor {
 public:
  explicit RefinedGroundExtractor(const RefinedGroundOptions& options) : options_(options) {}
  std::string name() const override { return "refined"; }
  GroundLabels extract(const RangeImage& image) const override;

 private:
  RefinedGroundOptions options_;
};

/// Zermas et al. 2017 ground plane fitting (reference section 7) on the vehicle-frame points.
class GpfGroundExtractor final : public GroundExtractor {
 public:
  /// mount_height = sensor.mount.z: the reflection cut sits sensor_height x 1.5 below it.
  GpfGroundExtractor(const GpfGroundOptions& options, double mount_height)
      : options_(options), mount_height_(mount_height) {}
  std::string name() const override { return "gpf"; }
  GroundLabels extract(const RangeImage& image) const override;

 private:
  GpfGroundOptions options_;
  double mount_height_;
};

/// Labels with kNoReturn on empty cells and kNonGround elsewhere: every extractor's start.
GroundLabels empty_ground_labels(const RangeImage& image);

}  // namespace lidar_slam
