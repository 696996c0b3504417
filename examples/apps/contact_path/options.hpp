/// @brief The command line of contact_path: options, their defaults and the parser (docs/contact_path.md).
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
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

/// What the command line asks for. The law is chosen by its parts' names (--normal, --tangential,
/// --rolling; no dashpots: the path has no time); its parameters are the options `--NAME` of the
/// declarations its parts bring, with their defaults; R_nb is `--rnb` in the hosts' one syntax.
struct Options {
  mc::Parameters<double> parameters;
  mc::PartNames parts;                                ///< --normal, --tangential, --rolling
  mc::RnbSource rnb = mc::RnbSource::parse("10410");  ///< --rnb R (N) or eq12/FORM (of each row's eps)
  std::vector<std::string> given;                     ///< the options the command line set, each once
  bool unbonded = false;                              ///< --unbonded: the contact starts without a bond
  bool help = false;                                  ///< --help / -h
  std::string path = "-";                             ///< the input CSV; "-" is stdin
};

/// The slots a command line chooses, with the parts each offers.
struct SlotOption {
  const char* option;
  std::string mc::PartNames::*name;
  std::string (*names)(const char*);
};
inline const std::array<SlotOption, 3> slot_options{{
    {"--normal", &mc::PartNames::normal, [](const char* s) { return mc::NormalParts::names(s); }},
    {"--tangential", &mc::PartNames::tangential, [](const char* s) { return mc::TangentialParts::names(s); }},
    {"--rolling", &mc::PartNames::rolling, [](const char* s) { return mc::RollingParts::names(s); }},
}};

/// The parameters the offered parts read (those of dashpots are not offered).
constexpr mc::ParameterList offered() {
  return mc::NormalParts::all_reads() | mc::TangentialParts::all_reads() | mc::RollingParts::all_reads();
}

inline std::string usage() {
  std::string text =
      "usage: contact_path [--normal N] [--tangential T] [--rolling R] [--NAME VALUE ...] [--unbonded]\n"
      "                    [--] [PATH.csv | -]   (after --, PATH may start with -)\n"
      "Drives one contact along the displacement path in PATH.csv (columns un,us,theta[,eps]; stdin\n"
      "if '-' or no path) and prints its response as CSV. See docs/contact_path.md.\n"
      "Parts (default: the paper's law, bonded, bonded, simplified; no dashpots: the path has no time):\n";
  for (const SlotOption& slot : slot_options)
    text += "  " + std::string(slot.option) + std::string(14 - std::strlen(slot.option), ' ') + slot.names("|") + "\n";
  text += "Parameters, declared by the parts that read them; each must be read by the chosen law:\n";
  for (const mc::ParameterDeclaration* d : offered()) {
    char line[320];
    const std::string fallback = d->kind == mc::Kind::scene ? " or eq12/" + mc::eq12_form_names() : "";
    std::snprintf(line, sizeof line, "  --%-9s %-7s %-7s default %-7g %s, %s%s\n", d->name, d->symbol, d->unit,
                  d->default_value, d->meaning, mc::range_text(d->range), fallback.c_str());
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
    if (options_ended || !(arg.size() > 1 && arg[0] == '-')) {  // the path ("-": stdin)
      if (have_path) throw input_error("more than one input path: " + quote(o.path, 0) + " and " + quote(arg, 0));
      o.path = arg;
      have_path = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      o.help = true;
      continue;
    }
    if (std::find(o.given.begin(), o.given.end(), arg) != o.given.end()) throw input_error(arg + ": given twice");
    o.given.push_back(arg);
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw input_error(arg + ": missing value");
      return argv[++i];
    };
    const auto slot =
        std::find_if(slot_options.begin(), slot_options.end(), [&](const SlotOption& s) { return arg == s.option; });
    const mc::ParameterDeclaration* parameter = arg.rfind("--", 0) == 0 ? offered().find(arg.substr(2)) : nullptr;
    if (slot != slot_options.end()) {
      o.parts.*slot->name = value();
    } else if (parameter && parameter->kind == mc::Kind::scene) {
      try {
        o.rnb = mc::RnbSource::parse(value());
      } catch (const std::invalid_argument& e) {
        throw input_error(arg + ": " + e.what());
      }
      if (o.rnb.kind == mc::RnbSource::Kind::variable)
        throw input_error(arg + ": contact_path has no variables; give a number or eq12/" + mc::eq12_form_names());
    } else if (parameter) {
      const std::string text = value();
      double number;
      if (!parse_number(text, number)) throw input_error(arg + ": " + quote(text) + " is not a number");
      o.parameters.set(*parameter, number);
    } else if (arg == "--unbonded") {
      o.unbonded = true;
    } else {
      throw input_error("unknown option " + quote(arg) + " (see --help)");
    }
  }
  // The one policy of every host: each part must exist, a parameter the chosen law does not read is
  // refused, and every one it reads is checked against its declaration.
  for (const SlotOption& slot : slot_options) {
    const std::string& name = o.parts.*slot.name;
    if (("|" + slot.names("|") + "|").find("|" + name + "|") == std::string::npos)
      throw input_error(std::string(slot.option) + ": " + quote(name) + " is not one of " + slot.names("|"));
  }
  for (const std::string& option : o.given) {
    const mc::ParameterDeclaration* d = offered().find(option.substr(2));
    if (!d) continue;
    try {
      mc::require_read(*d, o.parts);
      if (d->kind == mc::Kind::constant) mc::require(*d, o.parameters[*d]);
    } catch (const std::invalid_argument& e) {
      throw input_error(option + ": " + e.what());
    }
  }
  return o;
}

}  // namespace contact_path
