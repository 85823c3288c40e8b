// The report's plots read back as data: each SVG series carries its values (data-values,
// data-value) and its name, so these tests check what is drawn, not pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "lidar_slam/report/drift_report.h"
#include "lidar_slam/report/svg_plot.h"

namespace lidar_slam {
namespace {

/// 21 frames 1 m apart along x; the estimate off by (0.01, -0.02, 0.005) m per frame.
struct Drive {
  Trajectory reference, estimate;
  Drive() {
    for (int i = 0; i <= 20; ++i) {
      StampedPose p;
      p.stamp = 0.1 * i;
      p.pose.translation() = Eigen::Vector3d(i, 0.0, 0.0);
      reference.push_back(p);
      p.pose.translation() += Eigen::Vector3d(0.01, -0.02, 0.005) * i;
      estimate.push_back(p);
    }
  }
  EvalResult evaluated() const {
    EvalSettings s;
    s.align = "origin";  // frame 0 has no offset: the errors stay as built
    return evaluate(estimate, pose_reference(reference, "gt.tum"), s);
  }
};

std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = element.find(key);
  if (at == std::string::npos) return "";
  const auto begin = at + key.size();
  return element.substr(begin, element.find('"', begin) - begin);
}

/// Every element `tag` ("<polyline", "<line") with its text up to the closing '>' of its
/// title, if any.
std::vector<std::string> elements(const std::string& svg, const std::string& tag) {
  std::vector<std::string> out;
  for (auto at = svg.find(tag + " "); at != std::string::npos; at = svg.find(tag + " ", at + 1)) {
    out.push_back(svg.substr(at, svg.find('\n', at) - at));
  }
  return out;
}

std::string title_of(const std::string& element) {
  const auto begin = element.find("<title>");
  if (begin == std::string::npos) return "";
  return element.substr(begin + 7, element.find("</title>") - begin - 7);
}

std::vector<Eigen::Vector2d> values_of(const std::string& element) {
  std::vector<Eigen::Vector2d> out;
  const std::string text = attribute(element, "data-values");
  for (std::size_t at = 0; at < text.size();) {
    double x = 0, y = 0;
    if (std::sscanf(text.c_str() + at, "%lf,%lf", &x, &y) != 2) break;
    out.emplace_back(x, y);
    const auto space = text.find(' ', at);
    at = space == std::string::npos ? text.size() : space + 1;
  }
  return out;
}

TEST(PlotViews, ErrorAlongPathColoursEverySegmentByTheErrorAtItsEnd) {
  const Drive drive;
  const EvalResult r = drive.evaluated();
  const std::string svg = error_along_path_svg({"lego", &r}, "demo");
  const double per_frame = Eigen::Vector3d(0.01, -0.02, 0.005).norm();
  std::vector<std::string> segments;
  for (const std::string& line : elements(svg, "<line")) {
    if (!attribute(line, "data-value").empty()) segments.push_back(line);
  }
  ASSERT_EQ(segments.size(), 20u);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double value = std::stod(attribute(segments[k], "data-value"));
    EXPECT_NEAR(value, per_frame * static_cast<double>(k + 1), 1e-4) << k;
  }
  const double top = per_frame * 20.0;
  EXPECT_EQ(attribute(segments.back(), "stroke"), scale_colour(top, 0.0, top));
  EXPECT_EQ(attribute(segments.back(), "stroke"), "#a50026");  // the scale's hot end
  EXPECT_NE(attribute(segments.front(), "stroke"), attribute(segments.back(), "stroke"));
  const auto bar = svg.find("<g class=\"colour-bar\"");
  ASSERT_NE(bar, std::string::npos);
  const std::string bar_tag = svg.substr(bar, svg.find('>', bar) - bar);
  EXPECT_NEAR(std::stod(attribute(bar_tag, "data-min")), 0.0, 1e-12);  // frame 0: no error
  EXPECT_NEAR(std::stod(attribute(bar_tag, "data-max")), top, 1e-4);
  EXPECT_NE(svg.find("position error (m)"), std::string::npos);
}

TEST(PlotViews, AxisErrorHasAPanelPerAxisWithEachMethodsSignedError) {
  const Drive drive;
  const EvalResult a = drive.evaluated(), b = drive.evaluated();
  const std::string svg = axis_error_svg({{"lego", &a}, {"gpf", &b}}, "demo");
  std::size_t panels = 0;
  for (auto at = svg.find("<svg "); at != std::string::npos; at = svg.find("<svg ", at + 1)) {
    ++panels;
  }
  EXPECT_EQ(panels, 4u);  // the picture and its three panels
  const Eigen::Vector3d per_frame(0.01, -0.02, 0.005);
  const char* const axes[] = {"x / east", "y / north", "z / up"};
  std::set<std::string> seen;
  for (const std::string& line : elements(svg, "<polyline")) {
    const std::string name = title_of(line);
    seen.insert(name);
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      if (name.find(axes[k]) != std::string::npos) axis = k;
    }
    ASSERT_GE(axis, 0) << name;
    const auto points = values_of(line);
    ASSERT_EQ(points.size(), 21u) << name;
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_NEAR(points[i].x(), static_cast<double>(i), 1e-4) << name;  // distance
      EXPECT_NEAR(points[i].y(), per_frame[axis] * static_cast<double>(i), 1e-4) << name;
    }
  }
  EXPECT_EQ(seen, (std::set<std::string>{"lego x / east", "lego y / north", "lego z / up",
                                         "gpf x / east", "gpf y / north", "gpf z / up"}));
}

// On KITTI the methods lie within centimetres of each other: drawn alike, only the last would
// show. Each gets its own colour, dash and width (widest first), the markers are drawn after
// every line, and the legend sits right of the plot box instead of over the ends.
TEST(PlotViews, OverlappingMethodsStayTellableAndTheLegendLeavesTheDataClear) {
  const Drive drive;
  const EvalResult r = drive.evaluated();
  const std::string svg =
      trajectories_svg({{"lego", &r}, {"refined", &r}, {"gpf", &r}}, "three alike");
  std::set<std::tuple<std::string, std::string, std::string>> styles;
  double previous_width = 1e9;
  for (const std::string& line : elements(svg, "<polyline")) {
    const std::string name = title_of(line);
    EXPECT_EQ(values_of(line).size(), 21u) << name;
    if (name.rfind("reference", 0) == 0) continue;
    const double width = std::stod(attribute(line, "stroke-width"));
    EXPECT_LT(width, previous_width) << name;  // later ones thinner, drawn inside
    previous_width = width;
    styles.emplace(attribute(line, "stroke"), attribute(line, "stroke-dasharray"),
                   attribute(line, "stroke-width"));
  }
  EXPECT_EQ(styles.size(), 3u);
  const auto last_line = svg.rfind("<polyline");
  const auto first_marker = svg.find("<circle");
  EXPECT_GT(first_marker, last_line);
  const auto box = svg.find("fill=\"none\" stroke=\"#444\"");
  const std::string box_tag = svg.substr(svg.rfind("<rect", box), box - svg.rfind("<rect", box));
  const double box_right =
      std::stod(attribute(box_tag, "x")) + std::stod(attribute(box_tag, "width"));
  const auto legend = svg.find("<g class=\"legend\">\n<rect");
  ASSERT_NE(legend, std::string::npos);
  const std::string legend_tag = svg.substr(legend + 19, svg.find('>', legend + 19) - legend - 19);
  EXPECT_GT(std::stod(attribute(legend_tag, "x")), box_right);
  // Start circle and end square for the reference and each method, plus the legend's pair.
  std::size_t squares = 0;
  for (auto at = svg.find("width=\"8\" height=\"8\""); at != std::string::npos;
       at = svg.find("width=\"8\" height=\"8\"", at + 1)) {
    ++squares;
  }
  EXPECT_EQ(squares, 5u);
}

}  // namespace
}  // namespace lidar_slam
