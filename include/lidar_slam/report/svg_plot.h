#pragma once
// A small, dependency-free line plot written as SVG text: axes with round-number ticks, a
// legend, and start/end markers. Numbers are printed with fixed precision so the same data
// gives byte-identical files.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace lidar_slam {

struct PlotSeries {
  /// The fields most plots set, in order; the rest keep their defaults.
  PlotSeries(std::string series_name = {}, std::vector<Eigen::Vector2d> series_points = {},
             std::string series_colour = "#1f77b4", bool is_dashed = false,
             bool with_ends = false)
      : name(std::move(series_name)),
        points(std::move(series_points)),
        colour(std::move(series_colour)),
        dashed(is_dashed),
        mark_ends(with_ends) {}
  std::string name;
  std::vector<Eigen::Vector2d> points;
  std::string colour;
  bool dashed;
  bool mark_ends;  ///< circle at the first point, square at the last
  /// stroke-dasharray, e.g. "8,3"; empty: "6,4" when dashed, else solid.
  std::string dash;
  double width = 2.0;  ///< stroke width (px); wider lines drawn first stay visible under others
  /// One value per point (e.g. the error there); when given, each segment is drawn alone in
  /// the colour of its end point's value on PlotOptions::value_label's scale, plus a colour bar.
  std::vector<double> values;
};

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool equal_aspect = false;  ///< one metre is as long in x as in y (top views)
  std::string value_label;    ///< colour bar title for series with values
  int width = 900;
  int height = 650;
};

/// Every polyline carries its data as data-values="x,y ..." (%.4f) and its name as <title>,
/// so a reader (or a test) gets the values back without undoing the pixel mapping. The legend
/// sits right of the plot box, never over the data.
std::string render_svg_plot(const std::vector<PlotSeries>& series, const PlotOptions& options);

/// Panels rendered by render_svg_plot stacked top to bottom in one picture.
std::string stack_svg_plots(const std::vector<std::string>& panels, int width, int panel_height);

/// The colour of `value` on a blue (lo) - yellow - red (hi) scale, as "#rrggbb".
std::string scale_colour(double value, double lo, double hi);

/// A fixed, colour-blind-friendly palette; the reference gets black by convention.
const char* palette_colour(std::size_t index);

/// Round-number ticks (1, 2, 5 x 10^k steps) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace lidar_slam
