/// @brief The run's tables: stress_strain.csv rows and summary.json (docs/biaxial.md).
#pragma once

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "text_file.hpp"

namespace biaxial {

/// One row of stress_strain.csv. Energies in J for the unit thickness (1 m), since bonds were installed.
struct Row {
  double axial_strain = 0;           ///< fraction, compression positive
  double deviatoric_stress_mpa = 0;  ///< sigma_1 - sigma_3 from the wall forces, MPa
  double volumetric_strain = 0;      ///< -dA/A_0 (compression positive), 2D
  long microcracks = 0;
  double e_boundary = 0, e_strain = 0, e_friction = 0, e_rolling = 0, e_kinetic = 0, e_bond = 0, e_damping = 0,
         e_residual = 0;
  double rnb = 0;          ///< R_nb handed to the laws at this strain, N (--rnb: a constant, or Eq. 12 in its form)
  double sigma_3_mpa = 0;  ///< the side walls' mean stress, MPa (their servo's target: --confining)
  double side_wall_speed_share = 0;  ///< the faster side wall's speed over its cap, at this row (not in the CSV)
};

inline constexpr const char* csv_header =
    "axial_strain,deviatoric_stress_mpa,volumetric_strain,microcracks,e_boundary,e_strain,e_friction,e_rolling,"
    "e_kinetic,e_bond,e_damping,e_residual,rnb,sigma_3_mpa";

inline void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::string text = std::string(csv_header) + '\n';
  char b[512];
  for (const Row& r : rows) {
    std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%ld,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g,%.6g\n", r.axial_strain,
                  r.deviatoric_stress_mpa, r.volumetric_strain, r.microcracks, r.e_boundary, r.e_strain, r.e_friction,
                  r.e_rolling, r.e_kinetic, r.e_bond, r.e_damping, r.e_residual, r.rnb, r.sigma_3_mpa);
    text += b;
  }
  plot::write_text_file(path, text);
}

/// A JSON object written in insertion order; values are numbers, strings or nested objects.
class Json {
 public:
  Json& add(const std::string& key, double v) {
    char b[64];
    if (std::isfinite(v))
      std::snprintf(b, sizeof b, "%.10g", v);
    else
      std::snprintf(b, sizeof b, "null");
    return raw(key, b);
  }
  Json& add(const std::string& key, long v) { return raw(key, std::to_string(v)); }
  Json& add(const std::string& key, int v) { return raw(key, std::to_string(v)); }
  Json& add(const std::string& key, unsigned long long v) { return raw(key, std::to_string(v)); }
  Json& add(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  Json& add(const std::string& key, const char* v) { return add(key, std::string(v)); }
  Json& add(const std::string& key, const std::string& v) { return raw(key, quote(v)); }
  Json& add(const std::string& key, const Json& v) { return raw(key, v.str(2)); }  // one level of nesting

  std::string str(int indent = 0) const {
    std::string pad(std::size_t(indent), ' ');
    std::string s = "{\n";
    for (std::size_t i = 0; i < items_.size(); ++i) {
      s += pad + "  " + quote(items_[i].first) + ": " + items_[i].second;
      s += i + 1 < items_.size() ? ",\n" : "\n";
    }
    return s + pad + "}";
  }

  void write(const std::string& path) const { plot::write_text_file(path, str() + '\n'); }

 private:
  Json& raw(const std::string& key, std::string value) {
    items_.emplace_back(key, std::move(value));
    return *this;
  }
  static std::string quote(const std::string& s) {
    std::string r = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') r += '\\';
      if (c == '\n') {
        r += "\\n";
        continue;
      }
      r += c;
    }
    return r + '"';
  }
  std::vector<std::pair<std::string, std::string>> items_;
};

}  // namespace biaxial
