#include "lidar_slam/sim/primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lidar_slam::sim {
namespace {

constexpr double kEpsilon = 1e-9;

/// Nearest root of the ray-sphere quadratic that lies ahead; the far root when inside.
double hit_sphere(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                  double t_max) {
  const Eigen::Vector3d oc = o - p.center;
  const double r = p.half.x();
  const double b = oc.dot(d);
  const double c = oc.squaredNorm() - r * r;
  const double disc = b * b - c;
  if (disc < 0.0) return -1.0;
  const double root = std::sqrt(disc);
  double t = -b - root;
  if (t <= kEpsilon) t = -b + root;
  return (t > kEpsilon && t < t_max) ? t : -1.0;
}

/// Vertical cylinder: the side (a 2-D circle problem) clipped to the height, then the caps.
double hit_cylinder(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                    double t_max) {
  const double r = p.half.x();
  const double z0 = p.center.z() - p.half.z(), z1 = p.center.z() + p.half.z();
  double best = t_max;
  bool found = false;
  auto consider = [&](double t) {
    if (t > kEpsilon && t < best) {
      best = t;
      found = true;
    }
  };
  const double ox = o.x() - p.center.x(), oy = o.y() - p.center.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12) {
    const double b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      for (double t : {(-b - root) / a, (-b + root) / a}) {
        const double z = o.z() + t * d.z();
        if (z >= z0 && z <= z1) consider(t);
      }
    }
  }
  if (std::abs(d.z()) > 1e-12) {
    for (double zc : {z0, z1}) {
      const double t = (zc - o.z()) / d.z();
      const double x = ox + t * d.x(), y = oy + t * d.y();
      if (x * x + y * y <= r * r) consider(t);
    }
  }
  return found ? best : -1.0;
}

/// Slab test in the box's own frame (yaw only, so z needs no turning).
double hit_box(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
               double t_max) {
  const Eigen::Vector3d rel = o - p.center;
  const double c = p.cos_yaw, s = p.sin_yaw;
  const double lo[3] = {c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z()};
  const double ld[3] = {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()};
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const double h = p.half[axis];
    if (std::abs(ld[axis]) < 1e-12) {
      if (lo[axis] < -h || lo[axis] > h) return -1.0;
      continue;
    }
    double t0 = (-h - lo[axis]) / ld[axis];
    double t1 = (h - lo[axis]) / ld[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return -1.0;
  }
  const double t = t_near > kEpsilon ? t_near : t_far;
  return (t > kEpsilon && t < t_max) ? t : -1.0;
}

}  // namespace

Primitive make_sphere(const Eigen::Vector3d& center, double radius, std::uint32_t label) {
  Primitive p;
  p.shape = Shape::kSphere;
  p.center = center;
  p.half = Eigen::Vector3d::Constant(radius);
  p.label = label;
  p.bound_radius = radius;
  return p;
}

Primitive make_cylinder(double x, double y, double z0, double z1, double radius,
                        std::uint32_t label) {
  Primitive p;
  p.shape = Shape::kCylinder;
  p.center = Eigen::Vector3d(x, y, 0.5 * (z0 + z1));
  p.half = Eigen::Vector3d(radius, radius, 0.5 * (z1 - z0));
  p.label = label;
  p.bound_radius = std::hypot(radius, p.half.z());
  return p;
}

Primitive make_box(double x, double y, double z0, const Eigen::Vector3d& size, double yaw,
                   std::uint32_t label) {
  Primitive p;
  p.shape = Shape::kBox;
  p.half = 0.5 * size;
  p.center = Eigen::Vector3d(x, y, z0 + p.half.z());
  p.cos_yaw = std::cos(yaw);
  p.sin_yaw = std::sin(yaw);
  p.label = label;
  p.bound_radius = p.half.norm();
  return p;
}

double intersect(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                 double t_max) {
  switch (p.shape) {
    case Shape::kSphere:
      return hit_sphere(p, origin, dir, t_max);
    case Shape::kCylinder:
      return hit_cylinder(p, origin, dir, t_max);
    case Shape::kBox:
      return hit_box(p, origin, dir, t_max);
  }
  return -1.0;
}

}  // namespace lidar_slam::sim
