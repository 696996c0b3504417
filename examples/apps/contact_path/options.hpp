/// @brief The command line of contact_path: options, their defaults and the parser (docs/contact_path.md).
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "microcontact/bond_strength.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_list.hpp"
#include "microcontact/spatial.hpp"
#include "parse.hpp"
#include "path_csv.hpp"

namespace contact_path {

namespace mc = microcontact;
namespace sp = microcontact::spatial;

/// The twisting parts a 3D law with the tangential part `Tangential` takes: K_t = K_s R^2 / 2 needs a K_s.
template <class Tangential>
using TwistingPartsWith = std::conditional_t<Tangential::present, sp::TwistingParts, mc::PartList<sp::NoTwisting>>;

/// The parts chosen, by slot: the planar slots, and in 3D the twisting slot.
struct PartChoice : mc::PartNames {
  std::string twisting = "bonded";  ///< --twisting; none by default where the tangential part is none
};

/// What the command line asks for. The law is chosen by its dimension (--dimension) and its parts'
/// names (--normal, --tangential, --rolling, in 3D --twisting; no dashpots: the path has no time); its
/// parameters are the options `--NAME` of the declarations its parts bring, with their defaults; R_nb is
/// `--rnb` in the hosts' one syntax.
struct Options {
  mc::Parameters<double> parameters;
  PartChoice parts;
  int dimension = 2;                                  ///< --dimension: 2 (disks) or 3 (spheres, the normal along z)
  mc::RnbSource rnb = mc::RnbSource::parse("10410");  ///< --rnb R (N) or eq12/FORM (of each row's eps)
  std::vector<std::string> given;                     ///< the options the command line set, each once
  bool unbonded = false;                              ///< --unbonded: the contact starts without a bond
  bool help = false;                                  ///< --help / -h
  std::string path = "-";                             ///< the input CSV; "-" is stdin
};

/// A slot a command line chooses, the parts it offers and the parameters they read.
struct SlotOption {
  const char* option;  ///< "--normal": the slot's name after the dashes
  std::string PartChoice::*name;
  std::string (*names)(const char*);
  mc::ParameterList (*reads)(const std::string&);           ///< of the part named so
  std::string (*readers)(const mc::ParameterDeclaration&);  ///< the parts that read it
  mc::ParameterList all_reads;
};

template <class List>
SlotOption slot_of(const char* option, std::string PartChoice::*name) {
  return {option,
          name,
          [](const char* separator) { return List::names(separator); },
          [](const std::string& part) { return List::reads(part); },
          [](const mc::ParameterDeclaration& d) { return List::readers(d); },
          List::all_reads()};
}

/// The slots of a 2D and of a 3D law; the 3D ones are the 2D ones and twisting.
inline const std::vector<SlotOption> planar_slots{
    slot_of<mc::NormalParts>("--normal", &mc::PartNames::normal),
    slot_of<mc::TangentialParts>("--tangential", &mc::PartNames::tangential),
    slot_of<mc::RollingParts>("--rolling", &mc::PartNames::rolling)};
inline const std::vector<SlotOption> spatial_slots{
    slot_of<mc::NormalParts>("--normal", &mc::PartNames::normal),
    slot_of<sp::TangentialParts>("--tangential", &mc::PartNames::tangential),
    slot_of<sp::RollingParts>("--rolling", &mc::PartNames::rolling),
    slot_of<sp::TwistingParts>("--twisting", &PartChoice::twisting)};
inline const std::vector<SlotOption>& slot_options(int dimension) {
  return dimension == 3 ? spatial_slots : planar_slots;
}
inline const SlotOption* find_slot(const std::vector<SlotOption>& slots, const std::string& option) {
  const auto slot = std::find_if(slots.begin(), slots.end(), [&](const SlotOption& s) { return option == s.option; });
  return slot == slots.end() ? nullptr : &*slot;
}

/// The parameters the offered parts of a dimension read (those of dashpots are not offered).
inline mc::ParameterList offered(int dimension) {
  mc::ParameterList all;
  for (const SlotOption& slot : slot_options(dimension)) all = all | slot.all_reads;
  return all;
}

inline std::string usage() {
  std::string text =
      "usage: contact_path [--dimension 2|3] [--normal N] [--tangential T] [--rolling R] [--twisting W]\n"
      "                    [--NAME VALUE ...] [--unbonded] [--] [PATH.csv | -]\n"
      "Drives one contact along the displacement path in PATH.csv (stdin if '-' or no path; after --, PATH\n"
      "may start with -) and prints its response as CSV. See docs/contact_path.md. The path's columns:\n"
      "  2D (disks, the default)                      " +
      detail::joined(planar_columns, ",", true) +
      "[,eps]\n"
      "  3D (--dimension 3, spheres, normal along z)  " +
      detail::joined(spatial_columns, ",", true) + "[,eps]\n" +
      "Parts (default: the paper's law, bonded, bonded, simplified; no dashpots: the path has no time):\n";
  const auto parts = [&](int dimension) {
    for (const SlotOption& slot : slot_options(dimension))
      text +=
          "  " + std::string(slot.option) + std::string(14 - std::strlen(slot.option), ' ') + slot.names("|") + "\n";
  };
  parts(2);
  text += "3D parts (default: bonded, bonded, simplified, bonded; twisting needs a tangential part, else none):\n";
  parts(3);
  text += "Parameters, declared by the parts that read them; each must be read by the chosen law:\n";
  const auto parameter = [&](const mc::ParameterDeclaration* d) {
    char line[320];
    const std::string fallback = d->kind == mc::Kind::scene ? " or eq12/" + mc::eq12_form_names() : "";
    std::snprintf(line, sizeof line, "  --%-9s %-7s %-7s default %-7g %s, %s%s\n", d->name, d->symbol, d->unit,
                  d->default_value, d->meaning, mc::range_text(d->range), fallback.c_str());
    text += line;
  };
  for (const mc::ParameterDeclaration* d : offered(2)) parameter(d);
  std::string shared;
  for (const mc::ParameterDeclaration* d : offered(3))
    if (offered(2).contains(*d)) shared += (shared.empty() ? "" : ", ") + std::string(d->name);
  text += "In 3D: " + shared + " as above, and\n";
  for (const mc::ParameterDeclaration* d : offered(3))
    if (!offered(2).contains(*d)) parameter(d);
  return text;
}

/// The one policy of every host (microcontact::require_read), over the slots of the dimension of `o`: a
/// parameter the chosen parts do not read is refused, naming the law and the offered parts that would read
/// it (no dashpots are offered). Throws std::invalid_argument.
inline void require_read(const mc::ParameterDeclaration& d, const Options& o) {
  mc::ParameterList reads;
  std::string law, readers;
  for (const SlotOption& slot : slot_options(o.dimension)) {
    const std::string &part = o.parts.*slot.name, by = slot.readers(d), name = slot.option + 2;
    reads = reads | slot.reads(part);
    law += name + "=" + part + " ";
    if (!by.empty()) readers += (readers.empty() ? "" : ", ") + name + "=" + by;
  }
  if (reads.contains(d)) return;
  throw std::invalid_argument(std::string("parameter '") + d.name + "' is not read by the law " + law +
                              "damping=" + o.parts.damping + " (it is read by " + readers + ")");
}

inline Options parse_options(int argc, char** argv) {
  Options o;
  bool have_path = false, options_ended = false;
  const mc::ParameterList any_parameter = offered(2) | offered(3);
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
    const SlotOption* slot = find_slot(spatial_slots, arg);  // the slots of either dimension
    const mc::ParameterDeclaration* parameter = arg.rfind("--", 0) == 0 ? any_parameter.find(arg.substr(2)) : nullptr;
    if (slot) {
      o.parts.*slot->name = value();
    } else if (arg == "--dimension") {
      const std::string text = value();
      if (text != "2" && text != "3") throw input_error(arg + ": " + quote(text) + " is not 2 or 3");
      o.dimension = text == "3" ? 3 : 2;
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
  const bool spatial = o.dimension == 3;
  const auto given = [&](const char* option) {
    return std::find(o.given.begin(), o.given.end(), option) != o.given.end();
  };
  // A slot or a parameter that only the other dimension has.
  const mc::ParameterList own = offered(o.dimension);
  for (const std::string& option : o.given) {
    if (find_slot(spatial_slots, option) && !find_slot(slot_options(o.dimension), option))
      throw input_error(option + ": the 2D laws have no " + option.substr(2) + " slot (give --dimension 3)");
    const mc::ParameterDeclaration* d = any_parameter.find(option.substr(2));
    if (d && !own.contains(*d))
      throw input_error(option + ": parameter '" + d->name + "' is read by " +
                        (spatial ? "2D parts only, and this is --dimension 3" : "3D parts only (give --dimension 3)"));
  }
  const std::string absent = sp::NoTangential<double>::name;
  if (spatial && o.parts.tangential == absent && !given("--twisting")) o.parts.twisting = absent;
  // The one policy of every host: each part must exist, a parameter the chosen law does not read is
  // refused, and every one it reads is checked against its declaration.
  for (const SlotOption& slot : slot_options(o.dimension)) {
    const std::string& name = o.parts.*slot.name;
    const auto offers = [&](const SlotOption* s) {
      return s && ("|" + s->names("|") + "|").find("|" + name + "|") != std::string::npos;
    };
    if (offers(&slot)) continue;
    if (spatial && offers(find_slot(planar_slots, slot.option)))
      throw input_error(std::string(slot.option) + ": " + quote(name) + " is a 2D part; the 3D parts are " +
                        slot.names("|"));
    throw input_error(std::string(slot.option) + ": " + quote(name) + " is not one of " + slot.names("|"));
  }
  if (spatial && o.parts.tangential == absent && o.parts.twisting != absent)
    throw input_error("--twisting: " + quote(o.parts.twisting) +
                      " needs a tangential part (K_t = K_s R^2 / 2), and --tangential is 'none'");
  for (const std::string& option : o.given) {
    const mc::ParameterDeclaration* d = own.find(option.substr(2));
    if (!d) continue;
    try {
      require_read(*d, o);
      if (d->kind == mc::Kind::constant) mc::require(*d, o.parameters[*d]);
    } catch (const std::invalid_argument& e) {
      throw input_error(option + ": " + e.what());
    }
  }
  return o;
}

}  // namespace contact_path
