/// @brief The command line of contact_path: options, their defaults and the parser (docs/contact_path.md).
#pragma once

#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "microcontact/bond_strength.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_list.hpp"
#include "parse.hpp"

namespace contact_path {

namespace mc = microcontact;

/// What the command line asks for. The laws' parameters are the options `--NAME` of microcontact's
/// parameter table, with its defaults (Table 3); the law is bonded, with the rolling part of --rolling.
struct Options {
  mc::Parameters<double> parameters;
  mc::PartNames parts;                                             ///< --rolling sets parts.rolling
  double rnb = mc::declaration(mc::Parameter::rnb).default_value;  ///< --rnb R, N: Eq. 12 at zero strain
  std::optional<mc::Eq12Form> eq12;  ///< --rnb eq12/FORM: R_nb from Eq. 12 at each row's eps
  std::vector<mc::Parameter> given;  ///< the parameters the command line set
  bool unbonded = false;             ///< --unbonded: the contact starts without a bond
  bool help = false;                 ///< --help / -h
  std::string path = "-";            ///< the input CSV; "-" is stdin
};

/// The parameters a contact_path law may read, whatever --rolling chooses.
inline bool offered(mc::Parameter p) {
  return mc::NormalParts::reads("bonded").contains(p) || mc::TangentialParts::reads("bonded").contains(p) ||
         !mc::RollingParts::readers(p).empty();
}

inline std::string usage() {
  std::string text = "usage: contact_path [--NAME VALUE ...] [--rnb eq12/" + mc::eq12_form_names() + "] [--rolling " +
                     mc::RollingParts::names() +
                     "]\n"
                     "                    [--unbonded] [--] [PATH.csv | -]   (after --, PATH may start with -)\n"
                     "Drives one bonded contact along the displacement path in PATH.csv (columns un,us,theta[,eps];\n"
                     "stdin if '-' or no path) and prints its response as CSV. See docs/contact_path.md.\n"
                     "Parameters (An et al. 2018, Table 3 by default); each must be read by the chosen law:\n";
  for (const auto& d : mc::parameter_table) {
    if (!offered(d.id)) continue;
    char line[256];
    std::snprintf(line, sizeof line, "  --%-9s %-7s %-4s default %-7g %s, %s\n", d.name, d.symbol, d.unit,
                  d.default_value, d.meaning, mc::range_text(d.range));
    text += line;
  }
  return text;
}

/// A bad command line or a bad input file; main prints "contact_path: " + what() and exits 2.
struct input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline Options parse_options(int argc, char** argv) {
  Options o;
  bool have_path = false, options_ended = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!options_ended && arg == "--") {  // what follows is the path, even if it starts with '-'
      options_ended = true;
      continue;
    }
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw input_error(arg + ": missing value");
      return argv[++i];
    };
    const auto number = [&](double& field) {
      const std::string text = value();
      if (!parse_number(text, field)) throw input_error(arg + ": " + quote(text) + " is not a number");
    };
    const mc::ParameterDeclaration* parameter = arg.rfind("--", 0) == 0 ? mc::find_parameter(arg.substr(2)) : nullptr;
    if (options_ended || !(arg.size() > 1 && arg[0] == '-')) {  // the path ("-": stdin)
      if (have_path) throw input_error("more than one input path: " + quote(o.path, 0) + " and " + quote(arg, 0));
      o.path = arg;
      have_path = true;
    } else if (parameter && offered(parameter->id)) {
      if (std::find(o.given.begin(), o.given.end(), parameter->id) != o.given.end())
        throw input_error(arg + ": given twice");
      o.given.push_back(parameter->id);
      if (parameter->id != mc::Parameter::rnb) {
        number(*o.parameters.field(parameter->id));
      } else {
        const std::string text = value();
        if (text.rfind("eq12/", 0) == 0) {
          try {
            o.eq12 = mc::parse_eq12_form(text.substr(5));
          } catch (const std::invalid_argument& e) {
            throw input_error(arg + ": " + e.what());
          }
        } else if (!parse_number(text, o.rnb)) {
          throw input_error(arg + ": " + quote(text) + " is neither a number nor eq12/" + mc::eq12_form_names());
        }
      }
    } else if (arg == "--rolling") {
      o.parts.rolling = value();
      if (!mc::RollingParts::contains(o.parts.rolling))
        throw input_error(arg + ": " + quote(o.parts.rolling) + " is not one of " + mc::RollingParts::names());
    } else if (arg == "--unbonded") {
      o.unbonded = true;
    } else if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else {
      throw input_error("unknown option " + quote(arg) + " (see --help)");
    }
  }
  // The one policy of every host: a parameter the chosen law does not read is refused, and every one
  // it reads is checked against its declaration.
  for (const mc::Parameter p : o.given) {
    const std::string option = std::string("--") + mc::declaration(p).name;
    try {
      mc::require_read(p, o.parts);
      if (p != mc::Parameter::rnb) mc::require(p, *o.parameters.field(p));
      if (p == mc::Parameter::rnb && !o.eq12) mc::require(p, o.rnb);
    } catch (const std::invalid_argument& e) {
      throw input_error(option + ": " + e.what());
    }
  }
  return o;
}

}  // namespace contact_path
