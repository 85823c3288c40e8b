#include "lidar_slam/report/svg_plot.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace lidar_slam {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(NiceTicks, RoundStepsCoveringTheRange) {
  const auto t = nice_ticks(-3.2, 47.0);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 10.0);
  EXPECT_LE(t.back(), 47.0);
  EXPECT_TRUE(nice_ticks(1.0, 1.0).empty());
  EXPECT_DOUBLE_EQ(nice_ticks(0.0, 0.7)[1], 0.2);  // 0.7 / 6 rounds up to a step of 0.2
}

TEST(SvgPlot, HasOnePolylinePerSeriesLegendAndEndMarkers) {
  PlotSeries a{"reference", {{0, 0}, {10, 0}, {10, 5}}, "#000000", true, true};
  PlotSeries b{"lego <v2>", {{0, 0}, {9, 1}}, palette_colour(0), false, true};
  PlotOptions o;
  o.title = "top view";
  const std::string svg = render_svg_plot({a, b}, o);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "<circle"), 3u);                       // two starts + the legend's
  EXPECT_NE(svg.find("lego &lt;v2&gt;"), std::string::npos);  // escaped
  EXPECT_NE(svg.find("start / end"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(SvgPlot, EqualAspectKeepsMetresSquare) {
  // A 100 x 10 m path in a 900 x 650 picture: one metre must span as many pixels both ways.
  PlotSeries s{"path", {{0, 0}, {100, 10}}, "#000", false, false};
  PlotOptions o;
  o.equal_aspect = true;
  const std::string svg = render_svg_plot({s}, o);
  // The polyline's two vertices, from points="x0,y0 x1,y1" (parsed by hand: std::regex
  // trips a GCC false -Wmaybe-uninitialized in the sanitizer build).
  const std::size_t at = svg.find("points=\"");
  ASSERT_NE(at, std::string::npos);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  ASSERT_EQ(std::sscanf(svg.c_str() + at, "points=\"%lf,%lf %lf,%lf\"", &x0, &y0, &x1, &y1), 4);
  const double dx = x1 - x0;
  const double dy = y0 - y1;
  EXPECT_NEAR(dx / 100.0, dy / 10.0, 0.05);
}

TEST(SvgPlot, SameInputSameBytesAndNoNan) {
  PlotSeries s{"flat", {{0, 1}, {1, 1}, {2, 1}}, "#000", false, true};
  const std::string a = render_svg_plot({s}, {}), b = render_svg_plot({s}, {});
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("nan"), std::string::npos);  // a zero-height range still renders
  EXPECT_EQ(render_svg_plot({}, {}).find("nan"), std::string::npos);
}

}  // namespace
}  // namespace lidar_slam
