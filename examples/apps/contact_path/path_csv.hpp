/// @brief The input of contact_path: a CSV displacement path, read and validated whole (docs/contact_path.md).
#pragma once

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <istream>
#include <string>
#include <vector>

#include "parse.hpp"

namespace contact_path {

/// One row of the path: the cumulative relative displacement since the bond was installed. A 2D path
/// sets un, us, theta; a 3D one (normal fixed along z) un, us_x, us_y, theta_x, theta_y, theta_z.
struct PathRow {
  double un = 0;       ///< overlap, m (positive = compression)
  double us = 0;       ///< tangential displacement, m
  double theta = 0;    ///< relative rotation, rad
  double us_x = 0;     ///< 3D: tangential displacement along x, m
  double us_y = 0;     ///< 3D: tangential displacement along y, m
  double theta_x = 0;  ///< 3D: bending rotation about x, rad
  double theta_y = 0;  ///< 3D: bending rotation about y, rad
  double theta_z = 0;  ///< 3D: twist about the normal z, rad
  double eps = 0;      ///< the sample's axial strain, 1 (0 when the file has no eps column)
  int line = 0;        ///< the input line it came from (1 = the header)
};

/// The springs' stiffnesses of the run, for refusing a row whose spring force would overflow.
struct Stiffness {
  double kn = 0;  ///< K_n, N/m (Eq. 1)
  double ks = 0;  ///< K_s, N/m (Eq. 2)
  double kr = 0;  ///< K_r, N m/rad: K_n B^2 / 12 (Eq. 4), in 3D K_n R^2 / 4
  double kt = 0;  ///< 3D: K_t = K_s R^2 / 2, N m/rad
};

/// A column of a path, the row's field it fills and the spring it loads.
struct Column {
  const char* name;
  double PathRow::*field;
  double Stiffness::*stiffness;  ///< nullptr: no spring, and the column is optional (eps)
  const char* spring;            ///< the spring's stiffness in messages: "K_n" (its force is "K_n un")
};

/// The columns of a 2D and of a 3D path, in the order the output repeats them.
inline const std::vector<Column> planar_columns{{"un", &PathRow::un, &Stiffness::kn, "K_n"},
                                                {"us", &PathRow::us, &Stiffness::ks, "K_s"},
                                                {"theta", &PathRow::theta, &Stiffness::kr, "K_r"},
                                                {"eps", &PathRow::eps, nullptr, nullptr}};
inline const std::vector<Column> spatial_columns{{"un", &PathRow::un, &Stiffness::kn, "K_n"},
                                                 {"us_x", &PathRow::us_x, &Stiffness::ks, "K_s"},
                                                 {"us_y", &PathRow::us_y, &Stiffness::ks, "K_s"},
                                                 {"theta_x", &PathRow::theta_x, &Stiffness::kr, "K_r"},
                                                 {"theta_y", &PathRow::theta_y, &Stiffness::kr, "K_r"},
                                                 {"theta_z", &PathRow::theta_z, &Stiffness::kt, "K_t"},
                                                 {"eps", &PathRow::eps, nullptr, nullptr}};
inline const std::vector<Column>& columns(int dimension) { return dimension == 3 ? spatial_columns : planar_columns; }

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

/// The names of `columns` (only the required ones if `required`), joined by `separator`.
inline std::string joined(const std::vector<Column>& columns, const char* separator, bool required) {
  std::string text;
  for (const Column& c : columns)
    if (!required || c.stiffness) text += (text.empty() ? "" : separator) + std::string(c.name);
  return text;
}

inline const Column* find(const std::vector<Column>& columns, const std::string& name) {
  for (const Column& c : columns)
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace detail

/// Reads the whole path of a 2D or 3D contact (`dimension`, its columns columns(dimension)); throws
/// input_error naming `source`, the line and the column at the first problem: an empty input, a header
/// without a required column (or with an unknown or repeated column, a column of the other dimension
/// said so), no data row, a short or long row, an empty, non-numeric or non-finite value, an increment
/// (this row minus the previous one) or a spring force (K_n u_n, K_s u_s, K_r theta, and K times the
/// increment, with `k`) that overflows, and a read error (a directory, an I/O error).
/// Blank lines are skipped; a UTF-8 byte-order mark and CRLF line ends are accepted.
inline std::vector<PathRow> read_path(std::istream& in, const std::string& source, const Stiffness& k,
                                      int dimension = 2) {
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
  const std::vector<Column>& known = columns(dimension);

  if (!next_line())
    throw input_error(source + ": empty input: expected a header line with " + detail::joined(known, ",", true) +
                      "[,eps]");
  const std::vector<std::string> header = detail::split_fields(line);
  std::vector<const Column*> column_of;  // per CSV column
  for (std::size_t c = 0; c < header.size(); ++c) {
    const Column* column = detail::find(known, header[c]);
    if (!column) {
      const char* other = !detail::find(columns(dimension == 2 ? 3 : 2), header[c]) ? ""
                          : dimension == 2 ? "; it is a column of a 3D path: give --dimension 3"
                                           : "; it is a column of a 2D path, and this is --dimension 3";
      throw input_error(where(c) + ": unknown column " + quote(header[c]) + " (expected " +
                        detail::joined(known, ", ", false) + other + ")");
    }
    if (std::find(column_of.begin(), column_of.end(), column) != column_of.end())
      throw input_error(where(c) + ": column " + quote(header[c]) + " appears twice");
    column_of.push_back(column);
  }
  for (const Column& c : known)
    if (c.stiffness && std::find(column_of.begin(), column_of.end(), &c) == column_of.end())
      throw input_error(source + ": line " + std::to_string(line_number) + ": missing column '" + c.name +
                        "' (the header needs " + detail::joined(known, ", ", true) + "; eps is optional)");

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
      const Column& column = *column_of[c];
      row.*column.field = value;
      if (!column.stiffness) continue;  // eps: no spring
      const double step = value - previous.*column.field;
      if (!std::isfinite(step))
        throw input_error(at + ": " + quote(fields[c]) + " minus the previous row's value overflows");
      const double fk = k.*column.stiffness;
      if (!std::isfinite(fk * value) || !std::isfinite(fk * step))
        throw input_error(at + ": " + quote(fields[c]) + " makes the spring force " + column.spring + " " +
                          column.name + " (or its increment) overflow");
    }
    row.line = line_number;
    rows.push_back(row);
    previous = row;
  }
  if (rows.empty()) throw input_error(source + ": no data rows after the header");
  return rows;
}

}  // namespace contact_path
