#pragma once
// Composes projection, ground extraction, segmentation and feature extraction for one scan.
#include <memory>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/features.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam {

struct FrontEndTimings {
  double projection_ms = 0, ground_ms = 0, segmentation_ms = 0, features_ms = 0;
};

struct FrontEndResult {
  RangeImage image;
  GroundLabels ground;
  std::vector<int> segment;  ///< per cell: segment id > 0, 0 unlabelled, -1 ground/empty,
                             ///< 999999 outlier (LeGO's labelMat)
  Features features;
  FrontEndTimings timings;
};

class FrontEnd {
 public:
  /// Uses config.ground.method unless `ground_method` is non-empty.
  explicit FrontEnd(const Config& config, const std::string& ground_method = "");
  FrontEndResult process(const Scan& scan) const;
  const GroundExtractor& ground_extractor() const { return *ground_; }

 private:
  Config config_;
  std::unique_ptr<GroundExtractor> ground_;
};

}  // namespace lidar_slam
