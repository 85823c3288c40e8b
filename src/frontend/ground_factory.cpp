#include <memory>

#include "lidar_slam/common/error.h"
#include "lidar_slam/frontend/ground_methods.h"

namespace lidar_slam {

GroundLabels empty_ground_labels(const RangeImage& image) {
  GroundLabels labels;
  labels.rows = image.rows;
  labels.cols = image.cols;
  labels.cells.resize(image.range.size());
  for (std::size_t cell = 0; cell < image.range.size(); ++cell) {
    labels.cells[cell] =
        image.valid(static_cast<int>(cell)) ? GroundLabel::kNonGround : GroundLabel::kNoReturn;
  }
  return labels;
}

std::unique_ptr<GroundExtractor> make_ground_extractor(const std::string& method,
                                                       const GroundOptions& ground,
                                                       const SensorOptions& sensor) {
  if (method == "lego") return std::make_unique<LegoGroundExtractor>(ground.lego);
  if (method == "refined") return std::make_unique<RefinedGroundExtractor>(ground.refined);
  if (method == "gpf") return std::make_unique<GpfGroundExtractor>(ground.gpf, sensor.mount.z);
  throw Error(ErrorKind::kInput,
              "unknown ground method '" + method + "' (expected lego, refined or gpf)");
}

}  // namespace lidar_slam
