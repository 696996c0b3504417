// contact_path: drives one contact of An et al. (2018) through a prescribed relative-displacement
// path read from CSV and prints its response as CSV (docs/contact_path.md).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "microcontact/microcontact.hpp"
#include "options.hpp"
#include "path_csv.hpp"

namespace {

using namespace microcontact;
using contact_path::Options;
using contact_path::PathRow;

/// The whole run for one composed law: the loop is compiled once per composition. The tool checks
/// its own results: a non-finite force, energy or work ends the run with status 3 and nothing on stdout.
template <class Law>
int run(const Options& o, const std::vector<PathRow>& path, const std::string& source) {
  const Law law(o.parameters);
  const bool eq12_of_rows = o.rnb.kind == RnbSource::Kind::eq12;
  const ConstantStrength<double> constant(eq12_of_rows ? 0.0 : o.rnb.value);
  const Eq12InForm<double> eq12(o.rnb.form);
  typename Law::State state{};
  if (!o.unbonded) Law::install_bond(state);
  EnergyLedger<double> ledger;

  std::string out = "un,us,theta,eps,fn,fs,m,rnb,bonded,failure,e_strain,e_slip,e_roll,e_bond,work\n";
  PathRow previous;  // the contact starts at zero displacement and zero force
  Response<double> force;
  double work = 0;
  for (const PathRow& row : path) {
    Increment<double> in;
    in.overlap = row.un;
    in.d_shear = row.us - previous.us;
    in.d_rotation = row.theta - previous.theta;
    StepContext<double> step;
    step.rnb = eq12_of_rows ? eq12(row.eps) : constant();  // R_nb: once per step
    const Response<double> next = law.update(state, in, step, ledger);
    // Trapezoid rule along the path: the work of this step at the mean of the forces before and after it.
    work += 0.5 * ((force.fn + next.fn) * (row.un - previous.un) + (force.fs + next.fs) * in.d_shear +
                   (force.m + next.m) * in.d_rotation);
    force = next;
    previous = row;
    const double stored = law.stored_energy(state);
    const std::array<std::pair<const char*, double>, 8> results{{{"fn", next.fn},
                                                                 {"fs", next.fs},
                                                                 {"m", next.m},
                                                                 {"e_strain", stored},
                                                                 {"e_slip", ledger.slip},
                                                                 {"e_roll", ledger.rolling},
                                                                 {"e_bond", ledger.bond_total()},
                                                                 {"work", work}}};
    for (const auto& [name, value] : results)
      if (!std::isfinite(value)) {
        std::fprintf(stderr, "contact_path: %s: line %d: the result %s = %g is not finite; nothing printed\n",
                     source.c_str(), row.line, name, value);
        return 3;
      }
    char line[512];
    std::snprintf(line, sizeof line,
                  "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%s,%.10g,%.10g,%.10g,%.10g,%.10g\n", row.un,
                  row.us, row.theta, row.eps, next.fn, next.fs, next.m, step.rnb, Law::bonded(state) ? 1 : 0,
                  to_string(Law::failure(state)), stored, ledger.slip, ledger.rolling, ledger.bond_total(), work);
    out += line;
  }
  if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "contact_path: cannot write the output: %s\n", std::strerror(errno));
    return 1;
  }
  return 0;
}

/// Calls f(law) for the law of the parts named in `o` (each composition compiled once; no dashpots).
template <class F>
auto with_law(const Options& o, F&& f) {
  return NormalParts::visit(o.parts.normal, [&](auto normal) {
    return TangentialParts::visit(o.parts.tangential, [&](auto tangential) {
      return RollingParts::visit(o.parts.rolling, [&](auto rolling) {
        using Law = ContactLaw<double, decltype(normal)::template part, decltype(tangential)::template part,
                               decltype(rolling)::template part>;
        return f(Law(o.parameters));
      });
    });
  });
}

int dispatch(const Options& o, const std::vector<PathRow>& path, const std::string& source) {
  return with_law(o, [&](const auto& law) { return run<std::decay_t<decltype(law)>>(o, path, source); });
}

/// The stiffnesses of the chosen law, which the path reader needs (path_csv.hpp).
contact_path::Stiffness stiffness_of(const Options& o) {
  return with_law(o, [](const auto& law) {
    return contact_path::Stiffness{law.normal_stiffness(), law.shear_stiffness(), law.rolling_stiffness()};
  });
}

/// The input's name in messages: `<stdin>` for "-", else the path with its control bytes escaped.
std::string source_name(const std::string& path) {
  if (path == "-") return "<stdin>";
  const std::string q = contact_path::quote(path, 0);
  return q.substr(1, q.size() - 2);
}

std::vector<PathRow> read_input(const std::string& path, const contact_path::Stiffness& k) {
  const std::string source = source_name(path);
  if (path == "-") return contact_path::read_path(std::cin, source, k);
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw contact_path::input_error("cannot read '" + source + "': it is a directory");
  std::ifstream file(path);
  if (!file) throw contact_path::input_error("cannot open '" + source + "': " + std::strerror(errno));
  return contact_path::read_path(file, source, k);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<PathRow> path;
  Options options;
  try {
    options = contact_path::parse_options(argc, argv);
    if (options.help) {
      std::fputs(contact_path::usage().c_str(), stdout);
      return 0;
    }
    path = read_input(options.path, stiffness_of(options));  // the law checks what its parts derive
  } catch (const invalid_parameter& e) {
    std::fprintf(stderr, "contact_path: --%s: %s\n", e.name().c_str(), e.what());
    return 2;
  } catch (const contact_path::input_error& e) {
    std::fprintf(stderr, "contact_path: %s\n", e.what());
    return 2;
  }
  return dispatch(options, path, source_name(options.path));
}
