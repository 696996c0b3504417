/// @brief Line plots as SVG: axes with nice ticks, labels, several series and a legend, for the examples and
/// benchmarks.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "svg.hpp"

namespace plot {

struct Series {
  std::string name;
  std::string colour;
  std::vector<std::pair<double, double>> points;  ///< (x, y) in data units
  std::string dash = "";
};

/// Ticks at 1, 2 or 5 x 10^k covering [lo, hi] with about `count` intervals.
inline std::vector<double> nice_ticks(double lo, double hi, int count = 6) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

inline std::string tick_label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  double x_scale = 1, y_scale = 1;  ///< data are multiplied by these for display (e.g. 100 for %)

  void write(const std::string& path) const {
    const double W = 720, H = 460, left = 80, right = 190, top = 40, bottom = 60;
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const auto& s : series)
      for (const auto& [x, y] : s.points) {
        x0 = std::min(x0, x * x_scale), x1 = std::max(x1, x * x_scale);
        y0 = std::min(y0, y * y_scale), y1 = std::max(y1, y * y_scale);
      }
    if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    y0 = std::min(y0, 0.0);
    const auto xt = nice_ticks(x0, x1), yt = nice_ticks(y0, y1);
    x0 = std::min(x0, xt.front()), x1 = std::max(x1, xt.back());
    y0 = std::min(y0, yt.front()), y1 = std::max(y1, yt.back());
    if (!(x1 > x0)) x1 = x0 + 1;
    if (!(y1 > y0)) y1 = y0 + 1;
    const double pw = W - left - right, ph = H - top - bottom;
    const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
    const auto py = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };
    Svg svg(W, H);
    svg.text(left + pw / 2, 24, title, 16, "middle");
    for (double t : xt) {
      svg.line(px(t), top, px(t), top + ph, "#e4e4e4", 1);
      svg.line(px(t), top + ph, px(t), top + ph + 5, "black", 1);
      svg.text(px(t), top + ph + 20, tick_label(t), 12, "middle");
    }
    for (double t : yt) {
      svg.line(left, py(t), left + pw, py(t), "#e4e4e4", 1);
      svg.line(left - 5, py(t), left, py(t), "black", 1);
      svg.text(left - 8, py(t) + 4, tick_label(t), 12, "end");
    }
    svg.rect(left, top, pw, ph, "none", "black", 1);
    svg.text(left + pw / 2, H - 16, x_label, 14, "middle");
    svg.text(20, top + ph / 2, y_label, 14, "middle", -90);
    double legend_y = top + 10;
    for (const auto& s : series) {
      std::vector<std::pair<double, double>> p;
      p.reserve(s.points.size());
      for (const auto& [x, y] : s.points) p.emplace_back(px(x * x_scale), py(y * y_scale));
      svg.polyline(p, s.colour, 2, s.dash);
      if (series.size() > 1 || !s.name.empty()) {
        svg.polyline({{W - right + 14, legend_y}, {W - right + 44, legend_y}}, s.colour, 3, s.dash);
        svg.text(W - right + 50, legend_y + 4, s.name, 12);
        legend_y += 20;
      }
    }
    svg.write(path);
  }
};

}  // namespace plot
