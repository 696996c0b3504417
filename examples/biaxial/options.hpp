/// @brief Command-line options of the biaxial example, validated at the boundary (docs/biaxial.md).
#pragma once

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "microcontact/part_list.hpp"

namespace biaxial {

/// A bad command line: the message names the option. main() exits with status 2.
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Model { nonlinear, linear };
enum class Scalar { float64, float32 };
enum class Eq12Form { printed, cancelled, held };
enum class Stiffness { contact, particle };     ///< what Table 3's 6.2e8 N/m is (docs/biaxial.md, conventions)
enum class EtaHolds { ks, kn };                 ///< which stiffness stays at 6.2e8 N/m when eta changes
enum class FloaterRule { remove, grow, keep };  ///< disks with fewer than 2 contacts before bonding (--floaters)

struct Options {
  Model model = Model::nonlinear;      ///< nonlinear: R_nb from Eq. 12 at the axial strain; linear: 10 kN
  double eta = 1.0;                    ///< K_n / K_s, with K_s held at 620 MN/m
  double mu = 0.3;                     ///< friction coefficient (Table 3)
  std::string rolling = "simplified";  ///< a name of microcontact::RollingParts
  int particles = 6000;  ///< 0: from the grading at Fujian sand's size and the porosity (--particles auto)
  std::uint64_t seed = 1;
  double strain_end = 0.15;
  std::string out = "out/biaxial";
  bool quick = false;
  Scalar scalar = Scalar::float64;
  bool ledger = true;
  double dt_fraction = 0.2;        ///< time step / smallest critical step of one contact
  double prepare_dt_fraction = 0;  ///< the same for generation and confinement; 0 = dt_fraction
  Eq12Form eq12 = Eq12Form::held;  ///< Eq. 12 held at R_nb(0) across its poles, as printed (clamped), or cancelled
  Stiffness stiffness = Stiffness::particle;  ///< chosen by the search over the open inputs (docs/search.md)
  EtaHolds eta_holds = EtaHolds::ks;
  double width = 0;                 ///< contact width B, m; 0 = beta x mean radius
  double beta = 1.0;                ///< B = beta r_mean
  double inertial_number = 2.5e-4;  ///< I reached if the mean stress fell to half the confinement: sets the rate
  double local_damping = 0.3;       ///< Cundall's local damping coefficient (docs/search.md)
  double confining_mpa = 0.2;
  double porosity = 0.16;          ///< porosity the nominal disk sizes are scaled to (2D)
  double compaction_friction = 0;  ///< friction of the isotropic compaction (before Table 3's)
  FloaterRule floaters = FloaterRule::remove;
  std::uint64_t confinement_steps = 400000;  ///< step budget of each servo stage of the preparation
  bool force = false;                        ///< --force: accept a time-step fraction beyond stable_dt_fraction
  std::uint64_t checkpoint_every = 0;        ///< shearing steps between checkpoints; 0: none (checkpoint.hpp)
  std::string resume;                        ///< an interrupted run's folder to continue (result_set.hpp)
  std::vector<std::string> command_line;     ///< the arguments after the program name, kept in checkpoints
  bool help = false;

  std::string export_lammps;  ///< --export-lammps DIR: the prepared sample for LAMMPS (lammps_export.hpp); "" = none

  double preparation_dt_fraction() const { return prepare_dt_fraction > 0 ? prepare_dt_fraction : dt_fraction; }
};

/// The largest --dt-fraction (and --prepare-dt-fraction) measured stable: the biaxial sweep ran
/// 0.05 to 0.3 with energy residuals <= 1e-4 (docs/img/biaxial_sweep/sweep.md); at 1 the run blows up.
inline constexpr double stable_dt_fraction = 0.3;

/// --quick: a look at the test, not a rate-converged run (what it sets unless given).
inline constexpr int quick_particles = 1000;
inline constexpr double quick_inertial_number = 1e-3;

inline const char* to_string(Model m) { return m == Model::linear ? "linear" : "nonlinear"; }
inline const char* to_string(Eq12Form f) {
  return f == Eq12Form::cancelled ? "cancelled" : f == Eq12Form::held ? "held" : "printed";
}
inline const char* to_string(Stiffness s) { return s == Stiffness::particle ? "particle" : "contact"; }
inline const char* to_string(EtaHolds h) { return h == EtaHolds::kn ? "kn" : "ks"; }
inline const char* to_string(FloaterRule f) {
  return f == FloaterRule::grow ? "grow" : f == FloaterRule::keep ? "keep" : "delete";
}
inline const char* to_string(Scalar s) { return s == Scalar::float32 ? "float" : "double"; }

namespace detail {
/// `v` in the fewest digits that read back as `v` (0.30000000000000004 is not written 0.3).
inline std::string shortest(double v) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

}  // namespace detail

inline std::string usage_text() {
  return "usage: biaxial [--model nonlinear|linear] [--eta X] [--mu X] [--rolling " +
         microcontact::RollingParts::names() +
         "]\n"
         "               [--particles N] [--seed N] [--strain-end X] [--out DIR]\n"
         "               [--quick (" +
         std::to_string(quick_particles) + " disks, --inertial-number " + detail::shortest(quick_inertial_number) +
         ")]\n"
         "               [--scalar double|float] [--ledger on|off] [--dt-fraction X] [--width B | --beta X]\n"
         "               [--prepare-dt-fraction X] [--eq12 held|printed|cancelled]\n"
         "               [--stiffness contact|particle] [--eta-holds ks|kn] [--particles auto]\n"
         "               [--inertial-number X (default " +
         detail::shortest(Options{}.inertial_number) +
         ")] [--damping X] [--confining MPA] [--porosity X] [--force]\n"
         "               [--compaction-friction X] [--floaters delete|grow|keep]\n"
         "               [--confinement-steps N] [--export-lammps DIR] [--checkpoint-every STEPS]\n"
         "       biaxial --resume DIR [--checkpoint-every STEPS]\n"
         "The paper's biaxial test (An et al. 2018, section 2.4); see docs/biaxial.md.\n";
}

namespace detail {
inline double parse_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw usage_error("option " + option + ": '" + text + "' is not a finite number");
  return v;
}

inline void require(bool ok, const std::string& option, const std::string& text, const char* range) {
  if (!ok) throw usage_error("option " + option + ": '" + text + "' must be " + range);
}

template <class E>
E parse_choice(const std::string& option, const std::string& text, std::initializer_list<std::pair<const char*, E>> c) {
  std::string names;
  for (const auto& [name, value] : c) {
    if (text == name) return value;
    names += names.empty() ? name : std::string("|") + name;
  }
  throw usage_error("option " + option + ": '" + text + "' must be one of " + names);
}
}  // namespace detail

/// Parses argv; throws usage_error naming the option on anything unknown, missing or out of range.
/// `--quick` sets 1000 particles and an inertial number of 1e-3 (4 times the default rate), unless
/// --particles or --inertial-number is given: a small sample for a look, not a rate-converged run.
inline Options parse_options(int argc, const char* const* argv) {
  Options o;
  o.command_line.assign(argv + std::min(argc, 1), argv + argc);
  bool particles_given = false, rate_given = false;
  std::string run_option;  // one that --resume does not take
  std::vector<std::string> given;
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (std::find(given.begin(), given.end(), option) != given.end())
      throw usage_error("option " + option + " is given twice: give each option once");
    given.push_back(option);
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw usage_error("option " + option + " needs a value");
      return argv[++i];
    };
    // A folder's name that starts with '-' is an option left without its value (--out --quick).
    const auto folder = [&]() -> std::string {
      const std::string text = value();
      if (text.empty() || text[0] == '-')
        throw usage_error("option " + option + ": '" + text +
                          "' is not a folder's name (a folder whose name starts with '-' is written ./" + text + ")");
      return text;
    };
    const auto number = [&](const char* range, auto ok) {
      const std::string text = value();
      const double v = detail::parse_number(option, text);
      detail::require(ok(v), option, text, range);
      return v;
    };
    using detail::parse_choice;
    if (option != "--resume" && option != "--checkpoint-every" && run_option.empty()) run_option = option;
    if (option == "--help" || option == "-h") {
      o.help = true;
    } else if (option == "--quick") {
      o.quick = true;
    } else if (option == "--force") {
      o.force = true;
    } else if (option == "--model") {
      o.model = parse_choice<Model>(option, value(), {{"nonlinear", Model::nonlinear}, {"linear", Model::linear}});
    } else if (option == "--rolling") {
      o.rolling = value();
      if (!microcontact::RollingParts::contains(o.rolling))
        throw usage_error("option " + option + ": '" + o.rolling + "' must be one of " +
                          microcontact::RollingParts::names());
    } else if (option == "--scalar") {
      o.scalar = parse_choice<Scalar>(option, value(), {{"double", Scalar::float64}, {"float", Scalar::float32}});
    } else if (option == "--ledger") {
      o.ledger = parse_choice<bool>(option, value(), {{"on", true}, {"off", false}});
    } else if (option == "--eta") {
      o.eta = number("> 0", [](double v) { return v > 0; });
    } else if (option == "--mu") {
      o.mu = number(">= 0", [](double v) { return v >= 0; });
    } else if (option == "--particles" && i + 1 < argc && std::string(argv[i + 1]) == "auto") {
      o.particles = 0;
      particles_given = true;
      ++i;
    } else if (option == "--particles") {
      const double v = number("an integer in [50, 1000000] or auto",
                              [](double v) { return v >= 50 && v <= 1e6 && v == std::floor(v); });
      o.particles = int(v);
      particles_given = true;
    } else if (option == "--seed") {
      const std::string text = value();
      char* end = nullptr;
      errno = 0;
      o.seed = std::strtoull(text.c_str(), &end, 10);
      detail::require(
          !text.empty() && *end == '\0' && text.find_first_not_of("0123456789") == std::string::npos && errno != ERANGE,
          option, text, "an integer in [0, 18446744073709551615]");
    } else if (option == "--strain-end") {
      o.strain_end = number("in (0, 0.3]", [](double v) { return v > 0 && v <= 0.3; });
    } else if (option == "--out") {
      o.out = folder();
    } else if (option == "--dt-fraction") {
      o.dt_fraction = number("in (0, 1]", [](double v) { return v > 0 && v <= 1; });
    } else if (option == "--prepare-dt-fraction") {
      o.prepare_dt_fraction = number("in (0, 1]", [](double v) { return v > 0 && v <= 1; });
    } else if (option == "--eq12") {
      o.eq12 = parse_choice<Eq12Form>(
          option, value(),
          {{"printed", Eq12Form::printed}, {"cancelled", Eq12Form::cancelled}, {"held", Eq12Form::held}});
    } else if (option == "--stiffness") {
      o.stiffness = parse_choice<Stiffness>(option, value(),
                                            {{"contact", Stiffness::contact}, {"particle", Stiffness::particle}});
    } else if (option == "--eta-holds") {
      o.eta_holds = parse_choice<EtaHolds>(option, value(), {{"ks", EtaHolds::ks}, {"kn", EtaHolds::kn}});
    } else if (option == "--width") {
      o.width = number("> 0 (m)", [](double v) { return v > 0; });
    } else if (option == "--beta") {
      o.beta = number("> 0", [](double v) { return v > 0; });
    } else if (option == "--inertial-number") {
      o.inertial_number = number("in (0, 0.1]", [](double v) { return v > 0 && v <= 0.1; });
      rate_given = true;
    } else if (option == "--damping") {
      o.local_damping = number("in [0, 1)", [](double v) { return v >= 0 && v < 1; });
    } else if (option == "--confining") {
      o.confining_mpa = number("> 0 (MPa)", [](double v) { return v > 0; });
    } else if (option == "--porosity") {
      o.porosity = number("in [0.1, 0.5]", [](double v) { return v >= 0.1 && v <= 0.5; });
    } else if (option == "--compaction-friction") {
      o.compaction_friction = number("in [0, 1]", [](double v) { return v >= 0 && v <= 1; });
    } else if (option == "--floaters") {
      o.floaters = parse_choice<FloaterRule>(
          option, value(), {{"delete", FloaterRule::remove}, {"grow", FloaterRule::grow}, {"keep", FloaterRule::keep}});
    } else if (option == "--confinement-steps") {
      o.confinement_steps = std::uint64_t(
          number("an integer in [2000, 1e8]", [](double v) { return v >= 2000 && v <= 1e8 && v == std::floor(v); }));
    } else if (option == "--export-lammps") {
      o.export_lammps = folder();
    } else if (option == "--checkpoint-every") {
      o.checkpoint_every = std::uint64_t(number("an integer in [1, 1e12] (shearing steps)",
                                                [](double v) { return v >= 1 && v <= 1e12 && v == std::floor(v); }));
    } else if (option == "--resume") {
      o.resume = folder();
    } else {
      throw usage_error("unknown option '" + option + "'");
    }
  }
  if (!o.resume.empty() && !run_option.empty() && !o.help)
    throw usage_error(
        "option --resume takes no other option but --checkpoint-every (the run's own are in its "
        "checkpoint), not " +
        run_option);
  if (std::find(given.begin(), given.end(), "--width") != given.end() &&
      std::find(given.begin(), given.end(), "--beta") != given.end())
    throw usage_error("options --width and --beta both set the contact width B: give one");
  if (o.quick && !particles_given) o.particles = quick_particles;
  if (o.quick && !rate_given) o.inertial_number = quick_inertial_number;
  for (const auto& [option, fraction] :
       {std::pair{"--dt-fraction", o.dt_fraction}, std::pair{"--prepare-dt-fraction", o.prepare_dt_fraction}})
    if (fraction > stable_dt_fraction && !o.force)
      throw usage_error("option " + std::string(option) + ": " + detail::shortest(fraction) +
                        " is beyond the largest fraction measured stable, " + detail::shortest(stable_dt_fraction) +
                        " (add --force to run it anyway)");
  return o;
}

}  // namespace biaxial
