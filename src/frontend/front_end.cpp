#include "lidar_slam/frontend/front_end.h"

#include <chrono>

#include "lidar_slam/frontend/feature_extraction.h"
#include "lidar_slam/frontend/segmentation.h"

namespace lidar_slam {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

FrontEnd::FrontEnd(const Config& config, const std::string& ground_method)
    : config_(config),
      ground_(make_ground_extractor(ground_method.empty() ? config.ground.method : ground_method,
                                    config.ground, config.sensor)) {}

FrontEndResult FrontEnd::process(const Scan& scan) const {
  using Clock = std::chrono::steady_clock;
  FrontEndResult result;
  auto start = Clock::now();
  result.image = project_scan(scan, config_.sensor);
  result.timings.projection_ms = milliseconds_since(start);

  start = Clock::now();
  result.ground = ground_->extract(result.image);
  result.timings.ground_ms = milliseconds_since(start);

  start = Clock::now();
  SegmentedCloud segmented = segment_image(result.image, result.ground, config_.segmentation,
                                           config_.ground.lego.ground_scan_index);
  result.timings.segmentation_ms = milliseconds_since(start);

  start = Clock::now();
  result.features =
      extract_features(result.image, segmented, config_.features, config_.sensor.scan_period);
  result.timings.features_ms = milliseconds_since(start);
  result.segment = std::move(segmented.labels);
  return result;
}

}  // namespace lidar_slam
