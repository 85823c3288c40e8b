#pragma once
// Composes projection, ground extraction, segmentation and feature extraction for one scan.
#include <memory>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/feature_extraction.h"
#include "lidar_slam/frontend/features.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"
#include "lidar_slam/frontend/segmentation.h"

namespace lidar_slam {

struct FrontEndTimings {
  double projection_ms = 0, ground_ms = 0, segmentation_ms = 0, features_ms = 0;
};

/// Working storage of the stages, kept in the result so that process(scan, result) on the
/// same result allocates (almost) nothing: a sweep's buffers are a few megabytes, and
/// allocating them afresh costs more than the algorithms when the pages have to be faulted in.
struct FrontEndScratch {
  ProjectionScratch projection;
  SegmentedCloud segmented;
  std::vector<int> queue;
  FeatureBuffers features;
};

struct FrontEndResult {
  RangeImage image;
  GroundLabels ground;
  std::vector<int> segment;  ///< per cell: segment id > 0, 0 unlabelled, -1 ground/empty,
                             ///< 999999 outlier (LeGO's labelMat)
  Features features;
  FrontEndTimings timings;
  FrontEndScratch scratch;  ///< not an output
};

class FrontEnd {
 public:
  /// Uses config.ground.method unless `ground_method` is non-empty.
  explicit FrontEnd(const Config& config, const std::string& ground_method = "");
  FrontEndResult process(const Scan& scan) const;
  /// The same, reusing `result`'s storage: call it with the same result for every scan of a
  /// sequence. The outputs are identical to process(scan).
  void process(const Scan& scan, FrontEndResult& result) const;
  const GroundExtractor& ground_extractor() const { return *ground_; }

 private:
  Config config_;
  std::unique_ptr<GroundExtractor> ground_;
};

}  // namespace lidar_slam
