#pragma once
// All ground extractors share this interface; the rest of the pipeline never knows which one
// ran. A new method is one new file plus one name in make_ground_extractor.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lidar_slam/config/frontend_options.h"
#include "lidar_slam/config/sensor_options.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam {

enum class GroundLabel : std::int8_t { kNoReturn = -1, kNonGround = 0, kGround = 1 };

/// One label per range-image cell (row-major, same indexing as RangeImage).
struct GroundLabels {
  int rows = 0;
  int cols = 0;
  std::vector<GroundLabel> cells;
};

class GroundExtractor {
 public:
  virtual ~GroundExtractor() = default;
  virtual std::string name() const = 0;
  virtual GroundLabels extract(const RangeImage& image) const = 0;
};

/// method: lego | refined | gpf. Throws an input Error for an unknown name.
std::unique_ptr<GroundExtractor> make_ground_extractor(const std::string& method,
                                                       const GroundOptions& ground,
                                                       const SensorOptions& sensor);

}  // namespace lidar_slam
