/// @brief A minimal SVG writer: lines, polylines, circles, rectangles and text, for the pictures of the examples and benchmarks.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace plot {

/// Builds an SVG document in memory (coordinates in pixels, y down) and writes it to a file.
class Svg {
 public:
  Svg(double width, double height) : width_(width), height_(height) {
    body_.precision(5);
    rect(0, 0, width, height, "white", "none", 0);
  }

  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double stroke_width,
            double opacity = 1) {
    body_ << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2 << '"';
    if (!stroke.empty()) body_ << " stroke=\"" << stroke << '"';
    body_ << " stroke-width=\"" << stroke_width << '"';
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
    body_ << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_width << "\"";
    if (!dash.empty()) body_ << " stroke-dasharray=\"" << dash << "\"";
    body_ << " stroke-linejoin=\"round\" points=\"";
    for (const auto& [x, y] : points) body_ << x << ',' << y << ' ';
    body_ << "\"/>\n";
  }

  void circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke = "none",
              double stroke_width = 0) {
    body_ << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << r << '"';
    if (!fill.empty()) body_ << " fill=\"" << fill << '"';
    if (stroke != "none") body_ << " stroke=\"" << stroke << "\" stroke-width=\"" << stroke_width << "\"";
    body_ << "/>\n";
  }

  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke,
            double stroke_width) {
    body_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" fill=\"" << fill
          << "\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_width << "\"/>\n";
  }

  /// anchor: start, middle or end; rotate: degrees about (x, y).
  void text(double x, double y, const std::string& s, double size = 12, const std::string& anchor = "start",
            double rotate = 0) {
    body_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"" << size
          << "\" text-anchor=\"" << anchor << "\"";
    if (rotate != 0) body_ << " transform=\"rotate(" << rotate << ' ' << x << ' ' << y << ")\"";
    body_ << '>' << escape(s) << "</text>\n";
  }

  std::string str() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
        << "\" viewBox=\"0 0 " << width_ << ' ' << height_ << "\">\n"
        << body_.str() << "</svg>\n";
    return out.str();
  }

  void write(const std::string& path) const {
    std::ofstream f(path);
    f << str();
    if (!f) throw std::runtime_error("cannot write " + path);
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
