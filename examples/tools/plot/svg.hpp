/// @brief A minimal SVG writer: lines, polylines, circles, rectangles and text, for the pictures of the examples and
/// benchmarks.
#pragma once

#include <array>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "text_file.hpp"

namespace plot {

/// Builds an SVG document in memory (coordinates in pixels, y down) and writes it to a file.
class Svg {
 public:
  Svg(double width, double height) : width_(width), height_(height) { rect(0, 0, width, height, "white", "none", 0); }

  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double stroke_width,
            double opacity = 1) {
    body_ << "<line x1=\"" << num(x1) << "\" y1=\"" << num(y1) << "\" x2=\"" << num(x2) << "\" y2=\"" << num(y2) << '"';
    if (!stroke.empty()) body_ << " stroke=\"" << stroke << '"';
    body_ << " stroke-width=\"" << num(stroke_width) << '"';
    if (opacity < 1) body_ << " stroke-opacity=\"" << opacity << '"';
    body_ << "/>\n";
  }

  /// A group whose attributes (e.g. stroke="red") its elements inherit; an empty stroke or
  /// fill given to an element then leaves the attribute out.
  void open_group(const std::string& attributes) { body_ << "<g " << attributes << ">\n"; }
  void close_group() { body_ << "</g>\n"; }

  void polyline(const std::vector<std::pair<double, double>>& points, const std::string& stroke, double stroke_width,
                const std::string& dash = "") {
    if (points.empty()) return;
    body_ << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << num(stroke_width) << "\"";
    if (!dash.empty()) body_ << " stroke-dasharray=\"" << dash << "\"";
    body_ << " stroke-linejoin=\"round\" points=\"";
    for (const auto& [x, y] : points) body_ << num(x) << ',' << num(y) << ' ';
    body_ << "\"/>\n";
  }

  /// Straight segments (x1, y1, x2, y2) of one stroke width, as one path: a picture of thousands of
  /// contacts in a fraction of the bytes of as many lines.
  void segments(const std::vector<std::array<double, 4>>& lines, double stroke_width) {
    if (lines.empty()) return;
    body_ << "<path fill=\"none\" stroke-width=\"" << num(stroke_width) << "\" d=\"";
    for (const auto& l : lines)  // from (x1, y1) by (x2 - x1, y2 - y1): shorter than the end point
      body_ << 'M' << num(l[0]) << ' ' << num(l[1]) << 'l' << num(l[2] - l[0]) << ' ' << num(l[3] - l[1]);
    body_ << "\"/>\n";
  }

  /// Dots of one diameter at the given centres, as one path of zero-length round-capped strokes (the group or
  /// the caller's attributes give the stroke colour): a tenth of the bytes of as many circles.
  void dots(const std::vector<std::pair<double, double>>& centres, double diameter) {
    if (centres.empty()) return;
    body_ << "<path fill=\"none\" stroke-linecap=\"round\" stroke-width=\"" << num(diameter) << "\" d=\"";
    for (const auto& [x, y] : centres) body_ << 'M' << num(x) << ' ' << num(y) << "h0";
    body_ << "\"/>\n";
  }

  void circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke = "none",
              double stroke_width = 0) {
    body_ << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"" << num(r) << '"';
    if (!fill.empty()) body_ << " fill=\"" << fill << '"';
    if (stroke != "none") body_ << " stroke=\"" << stroke << "\" stroke-width=\"" << num(stroke_width) << "\"";
    body_ << "/>\n";
  }

  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke,
            double stroke_width) {
    body_ << "<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(w) << "\" height=\"" << num(h)
          << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"" << num(stroke_width) << "\"/>\n";
  }

  /// anchor: start, middle or end; rotate: degrees about (x, y).
  void text(double x, double y, const std::string& s, double size = 12, const std::string& anchor = "start",
            double rotate = 0) {
    body_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-family=\"sans-serif\" font-size=\"" << num(size)
          << "\" text-anchor=\"" << anchor << "\"";
    if (rotate != 0) body_ << " transform=\"rotate(" << num(rotate) << ' ' << num(x) << ' ' << num(y) << ")\"";
    body_ << '>' << escape(s) << "</text>\n";
  }

  std::string str() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_) << "\" height=\"" << num(height_)
        << "\" viewBox=\"0 0 " << num(width_) << ' ' << num(height_) << "\">\n"
        << body_.str() << "</svg>\n";
    return out.str();
  }

  void write(const std::string& path) const { write_text_file(path, str()); }

  /// A coordinate or length to a tenth of a pixel, which is all a picture needs: "12.3", "7", "-0.5".
  static std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    std::string t = b;
    if (t.size() > 2 && t.compare(t.size() - 2, 2, ".0") == 0) t.resize(t.size() - 2);
    return t == "-0" ? "0" : t;
  }

  static std::string escape(const std::string& s) {
    std::string r;
    for (char c : s) {
      switch (c) {
        case '&':
          r += "&amp;";
          break;
        case '<':
          r += "&lt;";
          break;
        case '>':
          r += "&gt;";
          break;
        case '"':
          r += "&quot;";
          break;
        default:
          r += c;
      }
    }
    return r;
  }

 private:
  double width_, height_;
  std::ostringstream body_;
};

}  // namespace plot
