#pragma once
// Each options struct lists its fields once, in a `visit` function next to the struct:
//
//   template <class V> void visit(V& v, FooOptions& o) {
//     v.field("max_range", o.max_range, "metres; farther returns are dropped", 0.0, 1000.0);
//     v.section("mount", o.mount, "LiDAR-to-vehicle extrinsic");
//   }
//
// The YAML loader, the resolved-config writer and the docs all walk that one list, so a new
// key is one line and can never be loaded but not written (or the other way round).
#include <limits>

namespace lidar_slam {

/// Inclusive bounds for a numeric field; the defaults mean "no bound".
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

}  // namespace lidar_slam
