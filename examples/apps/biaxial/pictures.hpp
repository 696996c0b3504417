/// @brief Pictures of the sample as SVG: force chains and microcracks by failure mode (Figs. 14-15, docs/biaxial.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "microcontact/failure.hpp"
#include "plot.hpp"
#include "svg.hpp"

namespace biaxial {

// The pictures here and the line plots of main.cpp are drawn with examples/tools/plot, which the benchmarks share.

/// What the pictures need of the scene at one instant, in m and N.
struct Snapshot {
  double strain = 0;                                ///< axial strain, fraction
  double left = 0, right = 0, bottom = 0, top = 0;  ///< wall positions, m
  struct Disk {
    double x, y, r;
  };
  struct Force {
    double x1, y1, x2, y2, fn;  ///< centre to centre; fn > 0 compression
  };
  struct Crack {
    double x, y;
    microcontact::Failure mode;
  };
  struct Segment {
    double x, y0, y1;  ///< a side wall's segment: its place and its ends
  };
  std::vector<Disk> disks;
  std::vector<Force> forces;
  std::vector<Crack> cracks;
  std::vector<Segment> segments;  ///< segmented side walls (--side-walls segmented); empty: rigid ones
};

namespace detail {
/// Frame shared by both pictures: the domain [x0, x1] x [y0, y1] (m) drawn at `scale` px/m, y up.
struct Frame {
  double x0, y0, scale, margin_left, margin_top, height_px;
  double px(double x) const { return margin_left + (x - x0) * scale; }
  double py(double y) const { return margin_top + height_px - (y - y0) * scale; }
};

/// The box's extent across: between the side walls, or between the outermost segments.
inline std::pair<double, double> across(const Snapshot& s) {
  double lo = s.left, hi = s.right;
  for (const auto& g : s.segments) lo = std::min(lo, g.x), hi = std::max(hi, g.x);
  return {lo, hi};
}

inline Frame frame_for(const Snapshot& s, double width_px) {
  const auto [lo, hi] = across(s);
  const double scale = width_px / (hi - lo);
  return {lo, s.bottom, scale, 20, 50, (s.top - s.bottom) * scale};
}

inline void draw_walls(plot::Svg& svg, const Snapshot& s, const Frame& f) {
  if (s.segments.empty())
    return svg.rect(f.px(s.left), f.py(s.top), (s.right - s.left) * f.scale, (s.top - s.bottom) * f.scale, "none",
                    "#333", 3);
  const auto [lo, hi] = across(s);
  for (const double y : {s.bottom, s.top}) svg.line(f.px(lo), f.py(y), f.px(hi), f.py(y), "#333", 3);
  for (const auto& g : s.segments) svg.line(f.px(g.x), f.py(g.y0), f.px(g.x), f.py(g.y1), "#333", 3);
}

inline std::string percent(double strain) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", 100 * strain);
  return b;
}
}  // namespace detail

/// Force chains: one line between the centres of each contact, its thickness proportional to |F_n|
/// (the largest as wide as a mean diameter), compression dark blue, tension red. Forces under 1 % of the
/// largest are left out (they would be thinner than a hairline).
inline void write_force_chains(const Snapshot& s, const std::string& path, double width_px = 320) {
  const auto f = detail::frame_for(s, width_px);
  const double legend = 60;
  plot::Svg svg(width_px + 40 + 150, f.height_px + 50 + legend);
  double largest = 0;
  for (const auto& c : s.forces) largest = std::max(largest, std::abs(c.fn));
  double mean_r = 0;
  for (const auto& d : s.disks) mean_r += d.r;
  // the largest force gets a line as wide as a mean disk's diameter
  const double thick = s.disks.empty() ? 3.0 : 2 * mean_r / double(s.disks.size()) * f.scale;
  svg.text(width_px / 2 + 20, 22, "Force chains at " + detail::percent(s.strain) + " % axial strain", 15, "middle");
  svg.text(width_px / 2 + 20, 40, "line width proportional to |F_n|", 11, "middle");
  const std::array<std::pair<bool, const char*>, 2> kinds{{{true, "#1b3a8c"}, {false, "#d62728"}}};
  for (const auto& [compression, colour] : kinds) {
    svg.open_group(std::string("stroke=\"") + colour + "\" stroke-linecap=\"round\"");
    std::map<long, std::vector<std::array<double, 4>>> by_width;  // in tenths of a pixel, as plot::Svg writes it
    for (const auto& c : s.forces) {
      if ((c.fn > 0) != compression || std::abs(c.fn) < 0.01 * largest) continue;
      const double width = std::max(0.15, thick * std::abs(c.fn) / largest);
      by_width[std::lround(10 * width)].push_back({f.px(c.x1), f.py(c.y1), f.px(c.x2), f.py(c.y2)});
    }
    for (const auto& [tenths, lines] : by_width) svg.segments(lines, 0.1 * double(tenths));
    svg.close_group();
  }
  detail::draw_walls(svg, s, f);
  const double lx = width_px + 50, ly = 80;
  svg.line(lx, ly, lx + 30, ly, "#1b3a8c", 4);
  svg.text(lx + 36, ly + 4, "compression", 12);
  svg.line(lx, ly + 22, lx + 30, ly + 22, "#d62728", 4);
  svg.text(lx + 36, ly + 26, "tension", 12);
  char b[64];
  std::snprintf(b, sizeof b, "max |F_n| = %.0f N", largest);
  svg.text(lx, ly + 52, b, 12);
  svg.write(path);
}

/// Colours of the failure modes (index = Failure).
inline const char* mode_colour(microcontact::Failure m) {
  switch (m) {
    case microcontact::Failure::tension:
      return "#d62728";
    case microcontact::Failure::shear:
      return "#1f77b4";
    case microcontact::Failure::rolling:
      return "#2ca02c";
    case microcontact::Failure::none:
      break;
  }
  return "#888";
}

/// Microcracks: the disks in light grey and a dot at the contact point of each broken bond,
/// coloured by failure mode, with a legend that counts each mode.
inline void write_microcracks(const Snapshot& s, const std::string& path, double width_px = 320) {
  const auto f = detail::frame_for(s, width_px);
  plot::Svg svg(width_px + 40 + 150, f.height_px + 110);
  svg.text(width_px / 2 + 20, 22, "Microcracks at " + detail::percent(s.strain) + " % axial strain", 15, "middle");
  svg.text(width_px / 2 + 20, 40, "dots: broken bonds by failure mode", 11, "middle");
  svg.open_group("stroke=\"#e6e6e6\"");
  std::map<long, std::vector<std::pair<double, double>>> by_diameter;  // in tenths of a pixel, as plot::Svg writes it
  for (const auto& d : s.disks) by_diameter[std::lround(20 * d.r * f.scale)].push_back({f.px(d.x), f.py(d.y)});
  for (const auto& [tenths, centres] : by_diameter) svg.dots(centres, 0.1 * double(tenths));
  svg.close_group();
  std::array<int, microcontact::failure_mode_count> count{};
  const double dot = std::max(1.2, 0.45 * (s.disks.empty() ? 1e-3 : s.disks.front().r) * f.scale);
  for (const auto mode :
       {microcontact::Failure::tension, microcontact::Failure::shear, microcontact::Failure::rolling}) {
    svg.open_group(std::string("stroke=\"") + mode_colour(mode) + "\"");
    std::vector<std::pair<double, double>> centres;
    for (const auto& c : s.cracks)
      if (c.mode == mode) centres.emplace_back(f.px(c.x), f.py(c.y));
    count[int(mode)] = int(centres.size());
    svg.dots(centres, 2 * dot);
    svg.close_group();
  }
  detail::draw_walls(svg, s, f);
  const double lx = width_px + 50, ly = 80;
  int row = 0;
  for (const auto mode :
       {microcontact::Failure::tension, microcontact::Failure::shear, microcontact::Failure::rolling}) {
    svg.circle(lx + 6, ly + 22 * row, 5, mode_colour(mode));
    svg.text(lx + 18, ly + 22 * row + 4,
             std::string(microcontact::to_string(mode)) + ": " + std::to_string(count[int(mode)]), 12);
    ++row;
  }
  svg.text(lx, ly + 22 * row + 8, "total: " + std::to_string(s.cracks.size()), 12);
  svg.write(path);
}

}  // namespace biaxial
