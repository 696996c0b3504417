/// @brief The command line of contact_path: options, their defaults and the parser (docs/contact_path.md).
#pragma once

#include <stdexcept>
#include <string>

#include "microcontact/parameters.hpp"
#include "microcontact/part_list.hpp"
#include "parse.hpp"

namespace contact_path {

/// What the command line asks for. Defaults: An et al. (2018), Table 3, through Parameters.
struct Options {
  microcontact::Parameters<double> parameters;  ///< --kn --ks --mu --rtb --width
  double bond_strength = 10410.0;               ///< --rnb, N: Eq. 12 at zero strain (Table 3 rounds it to 10 kN)
  bool eq12 = false;                            ///< --rnb eq12: R_nb from Eq. 12 at each row's eps
  std::string rolling = "simplified";           ///< --rolling: a name of microcontact::RollingParts (Eq. 11)
  bool unbonded = false;                        ///< --unbonded: the contact starts without a bond
  bool help = false;                            ///< --help / -h
  std::string path = "-";                       ///< the input CSV; "-" is stdin
};

inline std::string usage() {
  return "usage: contact_path [--kn 6.2e8] [--ks 6.2e8] [--mu 0.3] [--rnb 10410 | --rnb eq12] [--rtb 1e4]\n"
         "                    [--width 4e-4] [--rolling " +
         microcontact::RollingParts::names() +
         "] [--unbonded]\n"
         "                    [--] [PATH.csv | -]   (after --, PATH may start with -)\n"
         "Drives one bonded contact along the displacement path in PATH.csv (columns un,us,theta[,eps];\n"
         "stdin if '-' or no path) and prints its response as CSV. See docs/contact_path.md.\n";
}

/// A bad command line or a bad input file; main prints "contact_path: " + what() and exits 2.
struct input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The option that sets a Parameters field, for naming it in the library's invalid_parameter.
inline std::string option_for_parameter(const std::string& parameter) {
  if (parameter == "shear_strength") return "--rtb";
  if (parameter == "bond_strength") return "--rnb";
  return "--" + parameter;  // kn, ks, mu, width
}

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
    if (options_ended || !(arg.size() > 1 && arg[0] == '-')) {  // the path ("-": stdin)
      if (have_path) throw input_error("more than one input path: " + quote(o.path, 0) + " and " + quote(arg, 0));
      o.path = arg;
      have_path = true;
    } else if (arg == "--kn") {
      number(o.parameters.kn);
    } else if (arg == "--ks") {
      number(o.parameters.ks);
    } else if (arg == "--mu") {
      number(o.parameters.mu);
    } else if (arg == "--rtb") {
      number(o.parameters.shear_strength);
    } else if (arg == "--width") {
      number(o.parameters.width);
    } else if (arg == "--rnb") {
      const std::string text = value();
      o.eq12 = text == "eq12";
      if (!o.eq12 && !parse_number(text, o.bond_strength))
        throw input_error(arg + ": " + quote(text) + " is neither a number nor 'eq12'");
    } else if (arg == "--rolling") {
      o.rolling = value();
      if (!microcontact::RollingParts::contains(o.rolling))
        throw input_error(arg + ": " + quote(o.rolling) + " is not one of " + microcontact::RollingParts::names());
    } else if (arg == "--unbonded") {
      o.unbonded = true;
    } else if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else {
      throw input_error("unknown option " + quote(arg) + " (see --help)");
    }
  }
  return o;
}

}  // namespace contact_path
