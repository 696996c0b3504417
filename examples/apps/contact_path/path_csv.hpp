/// @brief The input of contact_path: a CSV displacement path, read and validated whole (docs/contact_path.md).
#pragma once

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <istream>
#include <string>
#include <vector>

#include "options.hpp"
#include "parse.hpp"

namespace contact_path {

/// One row of the path: the cumulative relative displacement since the bond was installed.
struct PathRow {
  double un = 0;     ///< overlap, m (positive = compression)
  double us = 0;     ///< tangential displacement, m
  double theta = 0;  ///< relative rotation, rad
  double eps = 0;    ///< the sample's axial strain, 1 (0 when the file has no eps column)
  int line = 0;      ///< the input line it came from (1 = the header)
};

/// The springs' stiffnesses of the run, for refusing a row whose spring force would overflow.
struct Stiffness {
  double kn = 0;  ///< K_n, N/m (Eq. 1)
  double ks = 0;  ///< K_s, N/m (Eq. 2)
  double kr = 0;  ///< K_r = K_n B^2 / 12, N m/rad (Eq. 4)
};

namespace detail {

inline std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

inline const std::array<const char*, 4> column_names{"un", "us", "theta", "eps"};
inline const std::array<const char*, 3> spring_forces{"K_n un", "K_s us", "K_r theta"};
inline double PathRow::*const column_fields[4] = {&PathRow::un, &PathRow::us, &PathRow::theta, &PathRow::eps};

}  // namespace detail

/// Reads the whole path; throws input_error naming `source`, the line and the column at the
/// first problem: an empty input, a header without un, us or theta (or with an unknown or
/// repeated column), no data row, a short or long row, an empty, non-numeric or non-finite value, an
/// increment (this row minus the previous one) or a spring force (K_n u_n, K_s u_s, K_r theta, and K
/// times the increment, with `k`) that overflows, and a read error (a directory, an I/O error).
/// Blank lines are skipped; a UTF-8 byte-order mark and CRLF line ends are accepted.
inline std::vector<PathRow> read_path(std::istream& in, const std::string& source, const Stiffness& k) {
  std::string line;
  int line_number = 0;
  const auto next_line = [&] {
    while (std::getline(in, line)) {
      ++line_number;
      if (line_number == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
      if (!trim(line).empty()) return true;
    }
    if (in.bad()) throw input_error(source + ": cannot read: " + std::strerror(errno));
    return false;
  };
  const auto where = [&](std::size_t column) {
    return source + ": line " + std::to_string(line_number) + ", column " + std::to_string(column + 1);
  };

  if (!next_line()) throw input_error(source + ": empty input: expected a header line with un,us,theta[,eps]");
  const std::vector<std::string> header = detail::split_fields(line);
  std::vector<int> field_of_column;  // index into detail::column_fields, per CSV column
  std::array<bool, 4> seen{};
  for (std::size_t c = 0; c < header.size(); ++c) {
    int f = 0;
    while (f < 4 && header[c] != detail::column_names[f]) ++f;
    if (f == 4) throw input_error(where(c) + ": unknown column " + quote(header[c]) + " (expected un, us, theta, eps)");
    if (seen[f]) throw input_error(where(c) + ": column " + quote(header[c]) + " appears twice");
    seen[f] = true;
    field_of_column.push_back(f);
  }
  for (int f = 0; f < 3; ++f)
    if (!seen[f])
      throw input_error(source + ": line " + std::to_string(line_number) + ": missing column '" +
                        detail::column_names[f] + "' (the header needs un, us, theta; eps is optional)");

  const std::array<double, 3> stiffness{k.kn, k.ks, k.kr};
  std::vector<PathRow> rows;
  PathRow previous;  // the contact starts at zero displacement
  while (next_line()) {
    const std::vector<std::string> fields = detail::split_fields(line);
    if (fields.size() > header.size())
      throw input_error(where(header.size()) + ": extra field (the header has " + std::to_string(header.size()) +
                        " columns)");
    PathRow row;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string at = where(c) + " (" + header[c] + ")";
      if (c >= fields.size())
        throw input_error(at + ": missing value (short row: " + std::to_string(fields.size()) + " of " +
                          std::to_string(header.size()) + " fields)");
      double value;
      if (fields[c].empty()) throw input_error(at + ": empty value");
      if (!parse_number(fields[c], value)) throw input_error(at + ": " + quote(fields[c]) + " is not a number");
      if (!std::isfinite(value)) throw input_error(at + ": " + quote(fields[c]) + " is not finite");
      const int f = field_of_column[c];
      row.*detail::column_fields[f] = value;
      if (f == 3) continue;  // eps: no spring
      const double step = value - previous.*detail::column_fields[f];
      if (!std::isfinite(step))
        throw input_error(at + ": " + quote(fields[c]) + " minus the previous row's value overflows");
      const double fk = stiffness[std::size_t(f)];
      if (!std::isfinite(fk * value) || !std::isfinite(fk * step))
        throw input_error(at + ": " + quote(fields[c]) + " makes the spring force " +
                          detail::spring_forces[std::size_t(f)] + " (or its increment) overflow");
    }
    row.line = line_number;
    rows.push_back(row);
    previous = row;
  }
  if (rows.empty()) throw input_error(source + ": no data rows after the header");
  return rows;
}

}  // namespace contact_path
