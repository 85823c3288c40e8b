#include "lidar_slam/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace lidar_slam {
namespace {

constexpr double kLeft = 75.0, kRight = 20.0, kTop = 45.0, kBottom = 60.0;
constexpr double kColourBar = 70.0;  // px right of the legend for a values series' scale

std::string num4(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", v);
  return buffer;
}

double legend_width(const std::vector<PlotSeries>& series) {
  std::size_t longest = 12;
  for (const auto& s : series) longest = std::max(longest, s.name.size());
  return 45.0 + 7.5 * static_cast<double>(longest);
}

bool has_values(const std::vector<PlotSeries>& series) {
  return std::any_of(series.begin(), series.end(),
                     [](const PlotSeries& s) { return !s.values.empty(); });
}

std::string dash_of(const PlotSeries& s) {
  if (!s.dash.empty()) return " stroke-dasharray=\"" + s.dash + "\"";
  return s.dashed ? " stroke-dasharray=\"6,4\"" : "";
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string tick_label(double v, double step) {
  const int digits = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, std::abs(v) < 1e-12 ? 0.0 : v);
  return buffer;
}

/// Data range -> pixels.
struct Frame {
  double x0, x1, y0, y1;      // data bounds
  double px0, px1, py0, py1;  // pixel box (py0 is the top)
  double x(double v) const { return px0 + (v - x0) / (x1 - x0) * (px1 - px0); }
  double y(double v) const { return py1 - (v - y0) / (y1 - y0) * (py1 - py0); }
};

Frame make_frame(const std::vector<PlotSeries>& series, const PlotOptions& o) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series) {
    for (const auto& p : s.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  }
  if (!std::isfinite(x0)) x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  // Never a zero-width axis; a little air around the data.
  const double span = std::max({x1 - x0, y1 - y0, 1e-3});
  if (x1 - x0 < 1e-9) x0 -= 0.5 * span, x1 += 0.5 * span;
  if (y1 - y0 < 1e-9) y0 -= 0.5 * span, y1 += 0.5 * span;
  const double mx = 0.05 * (x1 - x0), my = 0.05 * (y1 - y0);
  // The legend (and a colour bar) get their own strip right of the box, so no data hides.
  const double strip = legend_width(series) + 10.0 + (has_values(series) ? kColourBar : 0.0);
  Frame f{x0 - mx, x1 + mx,           y0 - my, y1 + my, kLeft, o.width - kRight - strip,
          kTop,    o.height - kBottom};
  if (o.equal_aspect) {
    const double sx = (f.px1 - f.px0) / (f.x1 - f.x0), sy = (f.py1 - f.py0) / (f.y1 - f.y0);
    if (sx > sy) {
      const double grow = ((f.px1 - f.px0) / sy - (f.x1 - f.x0)) / 2.0;
      f.x0 -= grow, f.x1 += grow;
    } else {
      const double grow = ((f.py1 - f.py0) / sx - (f.y1 - f.y0)) / 2.0;
      f.y0 -= grow, f.y1 += grow;
    }
  }
  return f;
}

void axes(std::ostringstream& out, const Frame& f, const PlotOptions& o) {
  out << "<rect x=\"" << num(f.px0) << "\" y=\"" << num(f.py0) << "\" width=\""
      << num(f.px1 - f.px0) << "\" height=\"" << num(f.py1 - f.py0)
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const auto xt = nice_ticks(f.x0, f.x1), yt = nice_ticks(f.y0, f.y1);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double t : xt) {
    const double x = f.x(t);
    out << "<line x1=\"" << num(x) << "\" y1=\"" << num(f.py0) << "\" x2=\"" << num(x) << "\" y2=\""
        << num(f.py1) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << num(x) << "\" y=\"" << num(f.py1 + 18) << "\" text-anchor=\"middle\">"
        << tick_label(t, xs) << "</text>\n";
  }
  for (double t : yt) {
    const double y = f.y(t);
    out << "<line x1=\"" << num(f.px0) << "\" y1=\"" << num(y) << "\" x2=\"" << num(f.px1)
        << "\" y2=\"" << num(y) << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << num(f.px0 - 8) << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\">"
        << tick_label(t, ys) << "</text>\n";
  }
  out << "<text x=\"" << num(0.5 * (f.px0 + f.px1)) << "\" y=\"" << num(o.height - 15.0)
      << "\" text-anchor=\"middle\">" << escape(o.x_label) << "</text>\n"
      << "<text transform=\"translate(18," << num(0.5 * (f.py0 + f.py1))
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape(o.y_label) << "</text>\n"
      << "<text x=\"" << num(0.5 * o.width) << "\" y=\"25\" text-anchor=\"middle\" "
      << "font-size=\"16\" font-weight=\"bold\">" << escape(o.title) << "</text>\n";
}

void data_values(std::ostringstream& out, const PlotSeries& s) {
  out << " data-values=\"";
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    out << (k ? " " : "") << num4(s.points[k].x()) << "," << num4(s.points[k].y());
  }
  out << "\"";
}

/// A values series: one <line> per segment in its end value's colour, data-value on each.
void coloured_segments(std::ostringstream& out, const Frame& f, const PlotSeries& s, double lo,
                       double hi) {
  out << "<g class=\"coloured\"><title>" << escape(s.name) << "</title>\n";
  for (std::size_t k = 1; k < s.points.size() && k < s.values.size(); ++k) {
    const auto& a = s.points[k - 1];
    const auto& b = s.points[k];
    out << "<line x1=\"" << num(f.x(a.x())) << "\" y1=\"" << num(f.y(a.y())) << "\" x2=\""
        << num(f.x(b.x())) << "\" y2=\"" << num(f.y(b.y())) << "\" stroke=\""
        << scale_colour(s.values[k], lo, hi) << "\" stroke-width=\"" << num(s.width)
        << "\" stroke-linecap=\"round\" data-value=\"" << num4(s.values[k]) << "\"/>\n";
  }
  out << "</g>\n";
}

void end_markers(std::ostringstream& out, const Frame& f, const PlotSeries& s) {
  const auto& a = s.points.front();
  const auto& b = s.points.back();
  out << "<circle cx=\"" << num(f.x(a.x())) << "\" cy=\"" << num(f.y(a.y()))
      << "\" r=\"5\" fill=\"white\" stroke=\"" << s.colour << "\" stroke-width=\"2\"/>\n"
      << "<rect x=\"" << num(f.x(b.x()) - 4) << "\" y=\"" << num(f.y(b.y()) - 4)
      << "\" width=\"8\" height=\"8\" fill=\"" << s.colour << "\"/>\n";
}

void polyline(std::ostringstream& out, const Frame& f, const PlotSeries& s) {
  out << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << num(s.width)
      << "\"" << dash_of(s);
  data_values(out, s);
  out << " points=\"";
  bool first = true;
  for (const auto& p : s.points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    out << (first ? "" : " ") << num(f.x(p.x())) << "," << num(f.y(p.y()));
    first = false;
  }
  out << "\"><title>" << escape(s.name) << "</title></polyline>\n";
}

/// Vertical colour bar of the values' scale, labelled with its ends, right of the legend.
void colour_bar(std::ostringstream& out, const Frame& f, const PlotOptions& o, double lo,
                double hi) {
  const double x = o.width - kRight - kColourBar + 25.0, top = f.py0 + 20.0;
  const double h = f.py1 - f.py0 - 40.0;
  constexpr int kSteps = 20;
  out << "<g class=\"colour-bar\" data-min=\"" << num4(lo) << "\" data-max=\"" << num4(hi)
      << "\">\n";
  for (int k = 0; k < kSteps; ++k) {
    const double v = hi - (hi - lo) * (k + 0.5) / kSteps;
    out << "<rect x=\"" << num(x) << "\" y=\"" << num(top + h * k / kSteps) << "\" width=\"14\" "
        << "height=\"" << num(h / kSteps + 0.5) << "\" fill=\"" << scale_colour(v, lo, hi)
        << "\"/>\n";
  }
  out << "<text x=\"" << num(x + 7) << "\" y=\"" << num(top - 6) << "\" text-anchor=\"middle\">"
      << num4(hi) << "</text>\n<text x=\"" << num(x + 7) << "\" y=\"" << num(top + h + 14)
      << "\" text-anchor=\"middle\">" << num4(lo) << "</text>\n<text transform=\"translate("
      << num(x - 10) << "," << num(top + 0.5 * h) << ") rotate(-90)\" text-anchor=\"middle\">"
      << escape(o.value_label) << "</text>\n</g>\n";
}

void legend(std::ostringstream& out, const Frame& f, const std::vector<PlotSeries>& series) {
  const bool ends =
      std::any_of(series.begin(), series.end(), [](const PlotSeries& s) { return s.mark_ends; });
  const double rows = static_cast<double>(series.size() + (ends ? 1 : 0));
  const double w = legend_width(series), h = 10.0 + 20.0 * rows;
  const double x = f.px1 + 10.0, y = f.py0;
  out << "<g class=\"legend\">\n<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\""
      << num(w) << "\" height=\"" << num(h)
      << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n";
  double row_y = y + 20.0;
  for (const auto& s : series) {
    out << "<line x1=\"" << num(x + 8) << "\" y1=\"" << num(row_y - 4) << "\" x2=\"" << num(x + 33)
        << "\" y2=\"" << num(row_y - 4) << "\" stroke=\""
        << (s.values.empty() ? s.colour : scale_colour(1.0, 0.0, 1.0)) << "\" stroke-width=\""
        << num(std::min(s.width, 4.0)) << "\"" << dash_of(s) << "/>\n"
        << "<text x=\"" << num(x + 40) << "\" y=\"" << num(row_y) << "\">" << escape(s.name)
        << "</text>\n";
    row_y += 20.0;
  }
  if (ends) {
    out << "<circle cx=\"" << num(x + 14) << "\" cy=\"" << num(row_y - 4)
        << "\" r=\"4\" fill=\"white\" stroke=\"#444\" stroke-width=\"2\"/>\n"
        << "<rect x=\"" << num(x + 25) << "\" y=\"" << num(row_y - 8)
        << "\" width=\"8\" height=\"8\" fill=\"#444\"/>\n"
        << "<text x=\"" << num(x + 40) << "\" y=\"" << num(row_y) << "\">start / end</text>\n";
  }
  out << "</g>\n";
}

}  // namespace

const char* palette_colour(std::size_t index) {
  // Okabe-Ito, without black (kept for the reference) and yellow (hard to see on white).
  static const char* const kColours[] = {"#d55e00", "#0072b2", "#009e73",
                                         "#cc79a7", "#e69f00", "#56b4e9"};
  return kColours[index % (sizeof(kColours) / sizeof(kColours[0]))];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  // Multiples of the step, not a running sum, so rounding does not creep into the labels.
  for (double k = std::ceil(lo / step); k * step <= hi + 1e-9 * step; k += 1.0) {
    ticks.push_back(k == 0.0 ? 0.0 : k * step);
  }
  return ticks;
}

std::string scale_colour(double value, double lo, double hi) {
  // Blue - cyan - yellow - red: ordered in lightness at the low end, alarming at the top.
  static const double kStops[][3] = {{49, 54, 149},   {69, 117, 180}, {116, 173, 209},
                                     {254, 224, 144}, {244, 109, 67}, {165, 0, 38}};
  constexpr int kLast = 5;
  const double t = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.0;
  const int k = std::min(static_cast<int>(t * kLast), kLast - 1);
  const double w = t * kLast - k;
  char out[8];
  int rgb[3];
  for (int c = 0; c < 3; ++c) {
    rgb[c] = static_cast<int>(std::lround((1.0 - w) * kStops[k][c] + w * kStops[k + 1][c]));
  }
  std::snprintf(out, sizeof out, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return out;
}

std::string stack_svg_plots(const std::vector<std::string>& panels, int width, int panel_height) {
  std::ostringstream out;
  const int height = panel_height * static_cast<int>(panels.size());
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\">\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    std::string panel = panels[k].substr(panels[k].find("<svg "));
    panel.insert(5, "y=\"" + std::to_string(panel_height * static_cast<int>(k)) + "\" ");
    out << panel;
  }
  out << "</svg>\n";
  return out.str();
}

std::string render_svg_plot(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  const Frame f = make_frame(series, options);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.width << "\" height=\""
      << options.height << "\" viewBox=\"0 0 " << options.width << " " << options.height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  axes(out, f, options);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : series) {
    for (const double v : s.values) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (hi <= lo) hi = lo + 1e-3;  // one value: still a scale
  for (const auto& s : series) {
    if (s.values.empty()) {
      polyline(out, f, s);
    } else {
      coloured_segments(out, f, s, lo, hi);
    }
  }
  // Markers after every line, so a later series never covers an earlier one's start or end.
  for (const auto& s : series) {
    if (s.mark_ends && !s.points.empty()) end_markers(out, f, s);
  }
  legend(out, f, series);
  if (has_values(series)) colour_bar(out, f, options, lo, hi);
  out << "</svg>\n";
  return out.str();
}

}  // namespace lidar_slam
