/// @brief Command-line options of the biaxial example, each declared once (docs/biaxial.md): the parser, the
/// help text, the checkpoint's fingerprint and summary.json's "parameters" all come from declare_options.
#pragma once

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bond.hpp"
#include "dem2d/local_damping.hpp"
#include "microcontact/bond_strength.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_list.hpp"
#include "number.hpp"

namespace biaxial {

/// A bad command line: the message names the option. main() exits with status 2.
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Scalar { float64, float32 };
enum class Stiffness { contact, particle };     ///< what Table 3's 6.2e8 N/m is (docs/biaxial.md, conventions)
enum class EtaHolds { ks, kn };                 ///< which stiffness stays at 6.2e8 N/m when eta changes
enum class FloaterRule { remove, grow, keep };  ///< floating disks before bonding (--floaters, --floater-contacts)
enum class SideWalls { rigid, segmented };      ///< the lateral boundary in shearing (--side-walls)

/// The names of an enumeration's values on the command line, in summary.json and in the checkpoint.
template <class E>
struct Choices;
template <>
struct Choices<Scalar> {
  static constexpr std::array<std::pair<const char*, Scalar>, 2> list{
      {{"double", Scalar::float64}, {"float", Scalar::float32}}};
};
template <>
struct Choices<Stiffness> {
  static constexpr std::array<std::pair<const char*, Stiffness>, 2> list{
      {{"contact", Stiffness::contact}, {"particle", Stiffness::particle}}};
};
template <>
struct Choices<EtaHolds> {
  static constexpr std::array<std::pair<const char*, EtaHolds>, 2> list{{{"ks", EtaHolds::ks}, {"kn", EtaHolds::kn}}};
};
template <>
struct Choices<FloaterRule> {
  static constexpr std::array<std::pair<const char*, FloaterRule>, 3> list{
      {{"delete", FloaterRule::remove}, {"grow", FloaterRule::grow}, {"keep", FloaterRule::keep}}};
};

template <>
struct Choices<SideWalls> {
  static constexpr std::array<std::pair<const char*, SideWalls>, 2> list{
      {{"rigid", SideWalls::rigid}, {"segmented", SideWalls::segmented}}};
};

template <class E, class = decltype(Choices<E>::list)>
const char* to_string(E value) {
  for (const auto& [name, v] : Choices<E>::list)
    if (v == value) return name;
  return "?";
}

/// The grain scale: disks generated in the paper's box, calibrated so that the mean peak of seeds 1-3 is
/// the paper's 6.7 MPa (examples/studies/calibrate.sh, docs/reproduction.md); --particles auto is the
/// true size of Fujian sand's grading.
inline constexpr int calibrated_particles = 3243;

/// What --rnb takes: R_nb in the hosts' one syntax (microcontact::RnbSource), without a variable.
struct RnbText {
  static bool contains(const std::string& text) {
    try {
      return microcontact::RnbSource::parse(text).kind != microcontact::RnbSource::Kind::variable;
    } catch (const std::invalid_argument&) {
      return false;
    }
  }
  static std::string names() { return "a number >= 0 (N) or eq12/" + microcontact::eq12_form_names(); }
};

/// The parameters of the bonds (--bond) and rolling parts (--rolling) that the scene does not set, a user's parts'
/// included: each is an option `--NAME`, with its declaration's name, unit, meaning, range and default. The scene
/// sets K_n and K_s (--eta, --stiffness: conventions.hpp), B (--width, or --beta) and R_nb (--rnb).
inline microcontact::ParameterList part_parameters() {
  namespace mc = microcontact;
  mc::ParameterList all;
  BondParts::apply<detail::EachPart>::call([&](auto normal) {
    using Normal = decltype(normal);
    all = all | Normal::template part<double>::reads |
          BondTangential<Normal::template part>::template part<double>::reads;
  });
  all = all | mc::RollingParts::all_reads();
  mc::ParameterList offered;
  for (const mc::ParameterDeclaration* d : all)
    if (d->kind == mc::Kind::constant && d != &mc::parameters::kn && d != &mc::parameters::ks &&
        d != &mc::parameters::width)
      offered = offered | mc::ParameterList{*d};
  return offered;
}

/// The values of part_parameters(), in its order: each the declaration's default until an option gives it.
struct PartValues {
  std::vector<std::pair<const microcontact::ParameterDeclaration*, double>> values;
  PartValues() {
    for (const microcontact::ParameterDeclaration* d : part_parameters()) values.emplace_back(d, d->default_value);
  }
  /// The value of `d`; throws std::out_of_range for a parameter that is not a part's option.
  double operator[](const microcontact::ParameterDeclaration& d) const {
    for (const auto& [declared, value] : values)
      if (declared == &d) return value;
    throw std::out_of_range(std::string("no option for the parameter '") + d.name + "'");
  }
};

struct Options {
  double eta = 1.0;
  std::string bond = "bonded";  ///< the normal and tangential bond: the paper's, or softening (softening.md)
  std::string rolling = "simplified";
  PartValues parts;  ///< the values of part_parameters(), one option each
  int particles =
      calibrated_particles;  ///< 0: from the grading at Fujian sand's size and the porosity (--particles auto)
  std::uint64_t seed = 1;
  double strain_end = 0.15;
  std::string out = "out/biaxial";
  bool quick = false;
  Scalar scalar = Scalar::float64;
  bool ledger = true;
  double dt_fraction = 0.2;
  double prepare_dt_fraction = 0;  ///< 0 = dt_fraction
  std::string rnb = "eq12/held";   ///< R_nb in the hosts' one syntax: a number (N) or eq12/FORM of the axial strain
  Stiffness stiffness = Stiffness::particle;  ///< chosen by the search over the open inputs (docs/search.md)
  EtaHolds eta_holds = EtaHolds::ks;
  double width = 0;  ///< contact width B, m; 0 = beta x mean radius
  double beta = 1.0;
  double inertial_number = 2.5e-4;
  double damping = 0.3;    ///< Cundall's alpha: this scene's choice, not dem2d's default (--damping says why)
  double confining = 0.2;  ///< MPa
  double porosity = 0.16;
  double compaction_friction = microcontact::parameters::mu.default_value;  ///< Table 3's
  FloaterRule floaters = FloaterRule::remove;
  int floater_contacts = 2;   ///< a disk with fewer contacts floats (PFC: 3; docs/biaxial.md, floaters)
  double stop_past_peak = 0;  ///< axial strain past the peak at which the run ends (0: run to --strain-end)
  SideWalls side_walls = SideWalls::rigid;  ///< the paper's full-height walls, or segments (docs/biaxial.md)
  int side_segments = 8;                    ///< with segmented side walls: about 10 mean diameters each
  std::uint64_t confinement_steps = 400000;
  bool force = false;
  std::uint64_t checkpoint_every = 0;
  std::string resume;
  std::string export_lammps;
  bool help = false;
  std::vector<std::string> command_line;  ///< the arguments after the program name, kept in checkpoints

  double preparation_dt_fraction() const { return prepare_dt_fraction > 0 ? prepare_dt_fraction : dt_fraction; }
};

/// The largest --dt-fraction (and --prepare-dt-fraction) measured stable: the biaxial sweep ran
/// 0.05 to 0.3 with energy residuals <= 1e-4 (docs/img/biaxial_sweep/sweep.md); at 1 the run blows up.
inline constexpr double stable_dt_fraction = 0.3;

/// The most segments a side: a segment of the paper's 80 mm box stays longer than the largest grain
/// (1.42 mm) to 15 % of axial strain (68 mm / 40).
inline constexpr int max_side_segments = 40;

/// --quick: a look at the test, not a rate-converged run (what it sets unless given).
inline constexpr int quick_particles = 1000;
inline constexpr double quick_inertial_number = 1e-3;

/// What the declaration of one option says: its name, the form of its value ("" for a switch), the
/// unit, its meaning, and whether it sets what the run computes (then the checkpoint's fingerprint and
/// summary.json's "parameters" carry it, under its key: the name without "--", '-' read as '_').
struct Option {
  std::string name;
  const char* value;
  const char* unit;
  std::string meaning;
  bool sets_the_run = true;
  std::string note = "";  ///< said after the range in --help

  std::string key() const {
    std::string k = name.substr(2);
    std::replace(k.begin(), k.end(), '-', '_');
    return k;
  }
};

/// A check of a number: its range as a message gives it, and the test.
struct Check {
  const char* range;
  bool (*ok)(double);
};

/// The choices of parts that read `d`, as options: "--bond softening", "--rolling nonlinear", joined by " or ";
/// `restricted` leaves out an option all of whose parts read it (a help line's note: "with ...").
inline std::string part_parameter_readers(const microcontact::ParameterDeclaration& d, bool restricted) {
  std::string joined;
  const auto add = [&](const char* option, const std::string& readers, const std::string& every) {
    if (!readers.empty() && !(restricted && readers == every))
      joined += (joined.empty() ? "" : " or ") + std::string(option) + " " + readers;
  };
  add("--bond", bond_readers(d), BondParts::names());
  add("--rolling", microcontact::RollingParts::readers(d), microcontact::RollingParts::names());
  return joined;
}

/// Every option, declared once. `v` is called with each declaration and the field it sets:
///   v.number(option, field, check), v.integer(option, field, lowest, highest[, word meaning 0]),
///   v.choice(option, field), v.part(option, field, PartList), v.switch_(option, field), v.folder(option, field).
/// A declared parameter (a law's, or the integrator's damping) takes its name, unit, meaning and check from its
/// declaration (law_option).
template <class O, class V>
void declare_options(O& o, V&& v) {
  namespace mc = microcontact;
  const auto law_option = [](const mc::ParameterDeclaration& d, std::string note) {
    return Option{std::string("--") + d.name, "X", d.unit, std::string(d.symbol) + ", " + d.meaning, true, note};
  };
  v.part(Option{"--rnb", "R", "", "R_nb, N (docs/laws/bond_strength.md): the paper's linear model is 10000"}, o.rnb,
         RnbText{});
  const std::string table3 = mc::detail::shortest(mc::parameters::ks.default_value) + " N/m";
  v.number(Option{"--eta", "X", "1", "K_n / K_s (--eta-holds: which one stays at " + table3 + ")"}, o.eta,
           Check{"> 0", [](double x) { return x > 0; }});
  v.part(Option{"--bond", "PART", "", "the normal and tangential bond (Eqs. 1-2; softening: docs/laws/softening.md)"},
         o.bond, BondParts{});
  v.part(Option{"--rolling", "PART", "", "the rolling part (Eqs. 3-11; softening: docs/laws/softening.md)"}, o.rolling,
         mc::RollingParts{});
  for (auto& [d, value] : o.parts.values) {
    const std::string readers = part_parameter_readers(*d, true);
    v.law(law_option(*d, readers.empty() ? "" : "with " + readers), *d, value);
  }
  v.integer(Option{"--particles", "N", "", "disks; auto: from the grading at Fujian sand's size and --porosity"},
            o.particles, 50, 1e6, "auto");
  v.integer(Option{"--seed", "N", "", "of the placement"}, o.seed, 0, 18446744073709551615.0);
  v.number(Option{"--strain-end", "X", "1", "axial strain at which the run ends"}, o.strain_end,
           Check{"in (0, 0.3]", [](double x) { return x > 0 && x <= 0.3; }});
  v.folder(Option{"--out", "DIR", "", "where the run's folder goes", false}, o.out);
  v.switch_(Option{"--quick", "", "",
                   "a look, not a rate-converged run: " + std::to_string(quick_particles) +
                       " disks and --inertial-number " + mc::detail::shortest(quick_inertial_number) + " unless given"},
            o.quick);
  v.choice(Option{"--scalar", "S", "", "the laws' scalar"}, o.scalar);
  v.choice(Option{"--ledger", "on|off", "", "book every joule (the energy figures and the self-check)"}, o.ledger);
  v.number(Option{"--dt-fraction", "X", "1", "time step / the smallest critical step of one contact"}, o.dt_fraction,
           Check{"in (0, 1]", [](double x) { return x > 0 && x <= 1; }});
  v.number(Option{"--prepare-dt-fraction", "X", "1", "the same for the preparation; 0: --dt-fraction"},
           o.prepare_dt_fraction, Check{"in (0, 1]", [](double x) { return x > 0 && x <= 1; }});
  v.choice(Option{"--stiffness", "S", "", "what Table 3's " + table3 + " is: a contact's or a particle's"},
           o.stiffness);
  v.choice(Option{"--eta-holds", "K", "", "which stiffness stays at " + table3 + " when --eta changes"}, o.eta_holds);
  v.law(law_option(mc::parameters::width, "default: --beta x the mean radius"), mc::parameters::width, o.width);
  v.number(Option{"--beta", "X", "1", "B / the mean radius"}, o.beta, Check{"> 0", [](double x) { return x > 0; }});
  v.number(
      Option{"--inertial-number", "X", "1", "I reached if the mean stress fell to half the confinement: sets the rate"},
      o.inertial_number, Check{"in (0, 0.1]", [](double x) { return x > 0 && x <= 0.1; }});
  v.law(law_option(dem2d::parameters::local_damping, "the search's choice for this scene (docs/search.md)"),
        dem2d::parameters::local_damping, o.damping);
  v.number(Option{"--confining", "X", "MPa", "confining stress"}, o.confining,
           Check{"> 0", [](double x) { return x > 0; }});
  v.number(Option{"--porosity", "X", "1", "porosity the nominal disk sizes are scaled to (2D)"}, o.porosity,
           Check{"in [0.1, 0.5]", [](double x) { return x >= 0.1 && x <= 0.5; }});
  v.number(Option{"--compaction-friction", "X", "1",
                  "friction of the generation and its equilibrium (stages 1-2a), before the run's laws"},
           o.compaction_friction, Check{"in [0, 1]", [](double x) { return x >= 0 && x <= 1; }});
  v.choice(Option{"--floaters", "RULE", "", "floating disks before bonding (--floater-contacts)"}, o.floaters);
  v.integer(Option{"--floater-contacts", "N", "", "a disk with fewer contacts (disks or walls) floats"},
            o.floater_contacts, 1, 6);
  v.number(Option{"--stop-past-peak", "X", "1",
                  "end the run this axial strain past the largest deviatoric stress so far (0: at --strain-end)"},
           o.stop_past_peak, Check{"in [0, 0.3]", [](double x) { return x >= 0 && x <= 0.3; }});
  v.choice(Option{"--side-walls", "B", "",
                  "the side walls in shearing: the paper's rigid ones, or segments each on its own servo"},
           o.side_walls);
  v.integer(Option{"--side-segments", "N", "", "segments per side", true, "with --side-walls segmented"},
            o.side_segments, 2, max_side_segments);
  v.integer(Option{"--confinement-steps", "N", "", "step budget of each servo stage of the preparation"},
            o.confinement_steps, 2000, 1e8);
  v.switch_(Option{"--force", "", "",
                   "accept a time-step fraction beyond the largest measured stable, or a float rate below its spacing"},
            o.force);
  v.integer(Option{"--checkpoint-every", "STEPS", "", "shearing steps between checkpoints (0: none)", false},
            o.checkpoint_every, 1, 1e12);
  v.folder(Option{"--resume", "DIR", "", "an interrupted run's folder to continue", false}, o.resume);
  v.folder(Option{"--export-lammps", "DIR", "", "the prepared sample for LAMMPS (docs/lammps.md)", false},
           o.export_lammps);
  v.switch_(Option{"--help", "", "", "this text", false}, o.help);
}

namespace detail {
inline std::string shortest(double v) { return microcontact::detail::shortest(v); }

/// An integer option's bound in digits (2^64, a double's nearest to the largest 64-bit integer, stands for it).
inline std::string digits(double v) {
  return v >= 18446744073709551615.0 ? "18446744073709551615" : std::to_string((unsigned long long)v);
}

/// A field's text, as --help, the fingerprint and the JSON give it.
inline std::string text(double v) { return shortest(v); }
inline std::string text(const std::string& v) { return v; }
inline std::string text(bool v) { return v ? "true" : "false"; }
inline std::string text(int v) { return std::to_string(v); }
inline std::string text(std::uint64_t v) { return std::to_string(v); }
template <class E, class = decltype(Choices<E>::list)>
std::string text(E v) {
  return to_string(v);
}
template <class E>
std::string choice_names(const E&) {
  std::string names;
  for (const auto& [name, value] : Choices<E>::list) names += (names.empty() ? "" : "|") + std::string(name);
  return names;
}
inline std::string choice_names(const bool&) { return "on|off"; }

/// Calls f(option, field) for each declaration: the visitors below that treat every kind alike.
template <class F>
struct EachField {
  F f;
  template <class T>
  void number(const Option& o, T& field, Check) {
    f(o, field);
  }
  template <class T>
  void law(const Option& o, const microcontact::ParameterDeclaration&, T& field) {
    f(o, field);
  }
  template <class T>
  void integer(const Option& o, T& field, double, double, const char* = nullptr) {
    f(o, field);
  }
  template <class T>
  void choice(const Option& o, T& field) {
    f(o, field);
  }
  template <class T, class L>
  void part(const Option& o, T& field, L) {
    f(o, field);
  }
  template <class T>
  void switch_(const Option& o, T& field) {
    f(o, field);
  }
  template <class T>
  void folder(const Option& o, T& field) {
    f(o, field);
  }
};
template <class O, class F>
void each_field(O& o, F f) {
  declare_options(o, EachField<F>{f});
}

/// Parses the value of one option (argv[i] is the option; i moves past its value).
struct Parser {
  Options& o;
  int argc;
  const char* const* argv;
  int& i;
  const std::string& given;  // the option on the command line
  bool matched = false;

  bool is(const Option& option) {
    if (matched || given != option.name) return false;
    matched = true;
    return true;
  }
  std::string value() {
    if (i + 1 >= argc) throw usage_error("option " + given + " needs a value");
    return argv[++i];
  }
  [[noreturn]] void refuse(const std::string& text, const std::string& range) {
    throw usage_error("option " + given + ": '" + text + "' must be " + range);
  }
  double parse_number(const std::string& text) {
    double v = 0;
    if (!formats::parse_number(text, v) || !std::isfinite(v))
      throw usage_error("option " + given + ": '" + text + "' is not a finite number");
    return v;
  }
  void number(const Option& option, double& field, Check check) {
    if (!is(option)) return;
    const std::string text = value();
    field = parse_number(text);
    if (!check.ok(field)) refuse(text, check.range);
  }
  void law(const Option& option, const microcontact::ParameterDeclaration& p, double& field) {
    if (!is(option)) return;
    const std::string text = value();
    field = parse_number(text);
    try {
      microcontact::require(p, field);
    } catch (const microcontact::invalid_parameter& e) {
      throw usage_error("option " + given + ": " + e.what());
    }
  }
  template <class T>
  void integer(const Option& option, T& field, double lowest, double highest, const char* word = nullptr) {
    if (!is(option)) return;
    const std::string text = value();
    if (word && text == word) {
      field = 0;
      return;
    }
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    const std::string range = "an integer in [" + digits(lowest) + ", " + digits(highest) + "]" +
                              (word ? std::string(" or ") + word : std::string());
    if (text.empty() || *end != '\0' || text.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE ||
        double(v) < lowest || double(v) > highest)
      refuse(text, range);
    field = T(v);
  }
  template <class E>
  void choice(const Option& option, E& field) {
    if (!is(option)) return;
    const std::string text = value();
    if constexpr (std::is_same_v<E, bool>) {
      if (text != "on" && text != "off") refuse(text, "one of on|off");
      field = text == "on";
    } else {
      for (const auto& [name, v] : Choices<E>::list)
        if (text == name) {
          field = v;
          return;
        }
      refuse(text, "one of " + choice_names(field));
    }
  }
  template <class L>
  void part(const Option& option, std::string& field, L) {
    if (!is(option)) return;
    field = value();
    if (!L::contains(field)) refuse(field, "one of " + L::names());
  }
  void switch_(const Option& option, bool& field) {
    if (is(option)) field = true;
  }
  void folder(const Option& option, std::string& field) {
    if (!is(option)) return;
    field = value();
    // A folder's name that starts with '-' is an option left without its value (--out --quick).
    if (field.empty() || field[0] == '-')
      throw usage_error("option " + given + ": '" + field +
                        "' is not a folder's name (a folder whose name starts with '-' is written ./" + field + ")");
  }
};

/// One line of --help per declaration.
struct Usage {
  std::string lines;
  template <class T>
  void line(const Option& option, const std::string& value, const T& field, const std::string& range = "") {
    char head[64];
    std::snprintf(head, sizeof head, "  %s %s", option.name.c_str(), value.c_str());
    std::string l = head;
    l.resize(std::max<std::size_t>(l.size() + 1, 34), ' ');
    l += option.meaning;
    if (*option.unit && std::string(option.unit) != "1") l += std::string(", ") + option.unit;
    if (!range.empty()) l += ", " + range;
    if (!option.note.empty()) l += "; " + option.note;
    std::string shown = text(field);
    if constexpr (std::is_same_v<T, bool>) shown = field ? "on" : "off";
    if (*option.value && !shown.empty()) l += "; default " + shown;
    lines += l + "\n";
  }
  template <class T>
  void number(const Option& o, const T& field, Check c) {
    line(o, o.value, field, c.range);
  }
  template <class T>
  void law(const Option& o, const microcontact::ParameterDeclaration& p, const T& field) {
    // A law's parameter left at 0 is derived by the run (its note says how): no default to show.
    if (field == T(0)) return line(o, o.value, std::string(), microcontact::range_text(p.range));
    line(o, o.value, field, microcontact::range_text(p.range));
  }
  template <class T>
  void integer(const Option& o, const T& field, double, double, const char* word = nullptr) {
    line(o, word ? std::string(o.value) + "|" + word : o.value, field);
  }
  template <class T>
  void choice(const Option& o, const T& field) {
    line(o, choice_names(field), field);
  }
  template <class T, class L>
  void part(const Option& o, const T& field, L) {
    line(o, L::names(), field);
  }
  template <class T>
  void switch_(const Option& o, const T& field) {
    line(o, "", field);
  }
  template <class T>
  void folder(const Option& o, const T& field) {
    line(o, o.value, field);
  }
};
}  // namespace detail

inline std::string usage_text() {
  detail::Usage usage;
  Options defaults;
  declare_options(defaults, usage);
  return "usage: biaxial [OPTION VALUE]...\n"
         "       biaxial --resume DIR [--checkpoint-every STEPS]\n"
         "The paper's biaxial test (An et al. 2018, section 2.4); see docs/biaxial.md. Options:\n" +
         usage.lines;
}

/// Parses argv; throws usage_error naming the option on anything unknown, missing or out of range.
/// `--quick` sets 1000 particles and an inertial number of 1e-3 (4 times the default rate), unless
/// --particles or --inertial-number is given: a small sample for a look, not a rate-converged run.
inline Options parse_options(int argc, const char* const* argv) {
  Options o;
  o.command_line.assign(argv + std::min(argc, 1), argv + argc);
  std::string run_option;  // one that --resume does not take
  std::vector<std::string> given;
  const auto was_given = [&](const char* option) {
    return std::find(given.begin(), given.end(), option) != given.end();
  };
  for (int i = 1; i < argc; ++i) {
    const std::string option = std::string(argv[i]) == "-h" ? "--help" : argv[i];
    if (was_given(option.c_str())) throw usage_error("option " + option + " is given twice: give each option once");
    given.push_back(option);
    if (option != "--resume" && option != "--checkpoint-every" && run_option.empty()) run_option = option;
    detail::Parser parser{o, argc, argv, i, option};
    declare_options(o, parser);
    if (!parser.matched) throw usage_error("unknown option '" + option + "'");
  }
  if (!o.resume.empty() && !run_option.empty() && !o.help)
    throw usage_error(
        "option --resume takes no other option but --checkpoint-every (the run's own are in its "
        "checkpoint), not " +
        run_option);
  if (was_given("--width") && was_given("--beta"))
    throw usage_error("options --width and --beta both set the contact width B: give one");
  for (const char* rolling_only : {"--width", "--beta"})
    if (was_given(rolling_only) &&
        !microcontact::RollingParts::reads(o.rolling).contains(microcontact::parameters::width))
      throw usage_error("option " + std::string(rolling_only) + ": the contact width B is not read by --rolling " +
                        o.rolling + " (it is read by --rolling " +
                        microcontact::RollingParts::readers(microcontact::parameters::width) + ")");
  for (const auto& [d, _] : o.parts.values)
    if (was_given(("--" + std::string(d->name)).c_str()) &&
        !microcontact::reads(bond_law(o.bond, o.rolling)).contains(*d))
      throw usage_error("option --" + std::string(d->name) + ": " + d->symbol + " is not read by --bond " + o.bond +
                        " --rolling " + o.rolling + " (it is read by " + part_parameter_readers(*d, false) + ")");
  if (was_given("--side-segments") && o.side_walls != SideWalls::segmented)
    throw usage_error("option --side-segments: the segments are read by --side-walls segmented only");
  if (o.quick && !was_given("--particles")) o.particles = quick_particles;
  if (o.quick && !was_given("--inertial-number")) o.inertial_number = quick_inertial_number;
  for (const auto& [option, fraction] :
       {std::pair{"--dt-fraction", o.dt_fraction}, std::pair{"--prepare-dt-fraction", o.prepare_dt_fraction}})
    if (fraction > stable_dt_fraction && !o.force)
      throw usage_error("option " + std::string(option) + ": " + detail::shortest(fraction) +
                        " is beyond the largest fraction measured stable, " + detail::shortest(stable_dt_fraction) +
                        " (add --force to run it anyway)");
  return o;
}

}  // namespace biaxial
