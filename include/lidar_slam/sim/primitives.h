#pragma once
// Analytic ray intersections with the solids the world is built from.
#include <Eigen/Core>
#include <cstdint>

namespace lidar_slam::sim {

enum class Shape : std::uint8_t { kSphere, kCylinder, kBox };

/// A solid with its class. Sphere: radius = half.x(). Cylinder (vertical): radius =
/// half.x(), half height = half.z(). Box: half extents along its own axes, turned by yaw
/// about the vertical.
struct Primitive {
  Shape shape = Shape::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Ones();
  double cos_yaw = 1.0, sin_yaw = 0.0;
  std::uint32_t label = 0;
  double bound_radius = 0.0;  ///< radius of a sphere around center holding the solid
};

Primitive make_sphere(const Eigen::Vector3d& center, double radius, std::uint32_t label);
Primitive make_cylinder(double x, double y, double z0, double z1, double radius,
                        std::uint32_t label);
/// A box from its footprint centre, size (length, width, height), base z and yaw.
Primitive make_box(double x, double y, double z0, const Eigen::Vector3d& size, double yaw,
                   std::uint32_t label);

/// Entry distance t in (0, t_max) of a ray (unit dir) into the solid, or a negative number.
/// A ray starting inside a solid sees its far side.
double intersect(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                 double t_max);

}  // namespace lidar_slam::sim
