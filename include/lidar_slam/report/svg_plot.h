#pragma once
// A small, dependency-free line plot written as SVG text: axes with round-number ticks, a
// legend, and start/end markers. Numbers are printed with fixed precision so the same data
// gives byte-identical files.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace lidar_slam {

struct PlotSeries {
  std::string name;
  std::vector<Eigen::Vector2d> points;
  std::string colour = "#1f77b4";
  bool dashed = false;
  bool mark_ends = false;  ///< circle at the first point, square at the last
};

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool equal_aspect = false;  ///< one metre is as long in x as in y (top views)
  int width = 900;
  int height = 650;
};

std::string render_svg_plot(const std::vector<PlotSeries>& series, const PlotOptions& options);

/// A fixed, colour-blind-friendly palette; the reference gets black by convention.
const char* palette_colour(std::size_t index);

/// Round-number ticks (1, 2, 5 x 10^k steps) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace lidar_slam
