#include "lidar_slam/frontend/front_end.h"

#include <chrono>
#include <utility>

#include "lidar_slam/common/stopwatch.h"
#include "lidar_slam/frontend/feature_extraction.h"
#include "lidar_slam/frontend/segmentation.h"

namespace lidar_slam {

FrontEnd::FrontEnd(const Config& config, const std::string& ground_method)
    : config_(config),
      ground_(make_ground_extractor(ground_method.empty() ? config.ground.method : ground_method,
                                    config.ground, config.sensor)) {}

FrontEndResult FrontEnd::process(const Scan& scan) const {
  FrontEndResult result;
  process(scan, result);
  return result;
}

void FrontEnd::process(const Scan& scan, FrontEndResult& result) const {
  using Clock = std::chrono::steady_clock;
  FrontEndScratch& scratch = result.scratch;
  auto start = Clock::now();
  project_scan(scan, config_.sensor, result.image, scratch.projection);
  result.timings.projection_ms = ms_since(start);

  start = Clock::now();
  result.ground = ground_->extract(result.image);
  result.timings.ground_ms = ms_since(start);

  start = Clock::now();
  segment_image(result.image, result.ground, config_.segmentation,
                config_.ground.lego.ground_scan_index, scratch.segmented, scratch.queue);
  result.timings.segmentation_ms = ms_since(start);

  start = Clock::now();
  extract_features(result.image, scratch.segmented, config_.features, config_.sensor.scan_period,
                   result.features, scratch.features);
  result.timings.features_ms = ms_since(start);
  // Swapped, not copied: the previous scan's labels become the next scan's working storage.
  std::swap(result.segment, scratch.segmented.labels);
}

}  // namespace lidar_slam
