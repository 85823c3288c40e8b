#pragma once
// The solids a road user is made of (car, truck, bus, pedestrian, cyclist), in its own frame:
// x forward, y left, z up, origin on the ground under the centre of its footprint.
#include <cstdint>
#include <string>
#include <vector>

#include "lidar_slam/sim/primitives.h"

namespace lidar_slam::sim {

/// One solid of a body. Box: footprint centre (x, y), base z0, size (length, width, height).
/// Vertical cylinder: axis at (x, y) from z0, size.x() = radius, size.z() = height. Sphere:
/// centre (x, y, z0), size.x() = radius.
struct BodyPart {
  Shape shape = Shape::kBox;
  double x = 0.0, y = 0.0, z0 = 0.0;  ///< metres in the body frame
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
};

struct Body {
  std::vector<BodyPart> parts;
  double half_length = 0.0, half_width = 0.0;  ///< metres: the footprint it stands on
};

/// The body of a road_user_kinds() kind; throws an internal Error for another name.
const Body& body_of(const std::string& kind);

/// A part placed with its body frame at (x, y, base), turned by yaw radians about the
/// vertical: a world primitive of class `label`.
Primitive place_part(const BodyPart& part, double x, double y, double base, double yaw,
                     std::uint32_t label);

}  // namespace lidar_slam::sim
