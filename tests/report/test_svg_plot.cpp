#include "lidar_slam/report/svg_plot.h"

#include <gtest/gtest.h>

#include <regex>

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
  const std::regex pts("points=\"([-0-9.]+),([-0-9.]+) ([-0-9.]+),([-0-9.]+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, pts));
  const double dx = std::stod(m[3]) - std::stod(m[1]);
  const double dy = std::stod(m[2]) - std::stod(m[4]);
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
