#include "lidar_slam/sim/body_shapes.h"

#include <cmath>

#include "lidar_slam/common/error.h"

namespace lidar_slam::sim {
namespace {

// Solids that touch the ground sink this far into it, so no gap shows on slopes.
constexpr double kSink = 0.3;

BodyPart box(double x, double z0, double length, double width, double height) {
  return {Shape::kBox, x, 0.0, z0, {length, width, height}};
}

/// Body and cabin of a 4.4 m x 1.8 m x 1.6 m car, on a wheel block so it does not float.
Body car() {
  return {{box(0.0, 0.3, 4.4, 1.8, 0.8), box(-0.3, 1.1, 2.4, 1.6, 0.5),
           box(0.0, -kSink, 3.6, 1.6, 0.3 + kSink)},
          2.2,
          0.9};
}

/// A 10 m box truck, 2.5 m wide: cab in front (3.1 m high), cargo box behind (4.0 m high).
Body truck() {
  return {{box(3.9, 0.5, 2.2, 2.5, 2.6), box(-1.2, 1.0, 7.6, 2.5, 3.0),
           box(0.0, -kSink, 9.6, 2.3, 1.0 + kSink)},
          5.0,
          1.25};
}

/// A 12 m city bus, 2.55 m wide and 3.2 m high.
Body bus() {
  return {
      {box(0.0, 0.35, 12.0, 2.55, 2.85), box(0.0, -kSink, 11.0, 2.3, 0.35 + kSink)}, 6.0, 1.275};
}

/// A walking person: a 0.4 m wide body to 1.5 m and a head to 1.74 m.
Body pedestrian() {
  return {{{Shape::kCylinder, 0.0, 0.0, -kSink, {0.2, 0.2, 1.5 + kSink}},
           {Shape::kSphere, 0.0, 0.0, 1.62, {0.12, 0.12, 0.12}}},
          0.2,
          0.2};
}

/// A bicycle (wheels and frame as one thin slab, 1.7 m long) and its rider to 1.78 m.
Body cyclist() {
  return {{box(0.0, -kSink, 1.7, 0.1, 0.7 + kSink),
           {Shape::kCylinder, -0.1, 0.0, 0.8, {0.18, 0.18, 0.75}},
           {Shape::kSphere, 0.0, 0.0, 1.67, {0.11, 0.11, 0.11}}},
          0.85,
          0.2};
}

}  // namespace

const Body& body_of(const std::string& kind) {
  static const Body kCar = car(), kTruck = truck(), kBus = bus(), kPedestrian = pedestrian(),
                    kCyclist = cyclist();
  if (kind == "car") return kCar;
  if (kind == "truck") return kTruck;
  if (kind == "bus") return kBus;
  if (kind == "pedestrian") return kPedestrian;
  if (kind == "cyclist") return kCyclist;
  throw Error(ErrorKind::kInternal, "no body for road user kind '" + kind + "'");
}

Primitive place_part(const BodyPart& part, double x, double y, double base, double yaw,
                     std::uint32_t label) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double px = x + c * part.x - s * part.y;
  const double py = y + s * part.x + c * part.y;
  switch (part.shape) {
    case Shape::kSphere:
      return make_sphere({px, py, base + part.z0}, part.size.x(), label);
    case Shape::kCylinder:
      return make_cylinder(px, py, base + part.z0, base + part.z0 + part.size.z(), part.size.x(),
                           label);
    case Shape::kBox:
      break;
  }
  return make_box(px, py, base + part.z0, part.size, yaw, label);
}

}  // namespace lidar_slam::sim
