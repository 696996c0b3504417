// contact_path: drives one contact of An et al. (2018), or of its 3D laws on spheres, through a prescribed
// relative-displacement path read from CSV and prints its response as CSV (docs/contact_path.md).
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

/// What a run does differently in 2D and in 3D: the law's increment of a path step from the increments
/// `dq` of the path's spring columns, the loads it returns (one per spring column, in their order: the
/// work of a step is their sum of load times increment) and the ledger's tallies, each named by its
/// output column.
template <class Law>
struct Dimension;

/// A contact of disks (ContactLaw): the path's columns un, us, theta.
template <template <class> class... Parts>
struct Dimension<ContactLaw<double, Parts...>> {
  using Law = ContactLaw<double, Parts...>;
  using Ledger = EnergyLedger<double>;
  static constexpr int number = 2;
  static constexpr std::array<const char*, 3> loads{"fn", "fs", "m"};
  static constexpr std::array<const char*, 3> tallies{"e_slip", "e_roll", "e_bond"};

  static Increment<double> increment(const PathRow& row, const std::array<double, 3>& dq) {
    Increment<double> in;
    in.overlap = row.un;
    in.d_shear = dq[1];
    in.d_rotation = dq[2];
    return in;
  }
  static std::array<double, 3> load(const Response<double>& r) { return {r.fn, r.fs, r.m}; }
  static std::array<double, 3> tally(const Ledger& l) { return {l.slip, l.rolling, l.bond_total()}; }
  static contact_path::Stiffness stiffness(const Law& law) {
    return {law.normal_stiffness(), law.shear_stiffness(), law.rolling_stiffness()};
  }
};

/// A contact of spheres (spatial::ContactLaw) with its normal fixed along z, so that the host's frame is
/// the contact's: the path's columns un, us_x, us_y (shear in the tangent plane), theta_x, theta_y
/// (bending), theta_z (twist); the loads F_n, F_s, the bending moment M_b and the twisting moment M_t
/// as m_z, since M = M_b + M_t n.
template <template <class> class... Parts>
struct Dimension<spatial::ContactLaw<double, Parts...>> {
  using Law = spatial::ContactLaw<double, Parts...>;
  using Ledger = spatial::EnergyLedger<double>;
  static constexpr int number = 3;
  static constexpr std::array<const char*, 6> loads{"fn", "fs_x", "fs_y", "m_x", "m_y", "m_z"};
  static constexpr std::array<const char*, 5> tallies{"e_slip", "e_roll", "e_twist", "e_bond", "e_exchange"};

  static spatial::Increment<double> increment(const PathRow& row, const std::array<double, 6>& dq) {
    spatial::Increment<double> in;
    in.normal = spatial::Vector3<double>::UnitZ();
    in.overlap = row.un;
    in.d_shear = {dq[1], dq[2], 0};
    in.d_bending = {dq[3], dq[4], 0};
    in.d_twist = dq[5];
    return in;
  }
  static std::array<double, 6> load(const spatial::Response<double>& r) {
    return {r.fn, r.fs.x(), r.fs.y(), r.m_bending.x(), r.m_bending.y(), r.m_twist};
  }
  static std::array<double, 5> tally(const Ledger& l) {
    return {l.slip, l.rolling, l.twisting, l.bond_total(), l.exchange};
  }
  static contact_path::Stiffness stiffness(const Law& law) {
    return {law.normal_stiffness(), law.shear_stiffness(), law.rolling_stiffness(), law.twisting_stiffness()};
  }
};

/// The whole run for one composed law: the loop is compiled once per composition. The tool checks
/// its own results: a non-finite force, energy or work ends the run with status 3 and nothing on stdout.
template <class Law>
int run(const Options& o, const std::vector<PathRow>& path, const std::string& source) {
  using D = Dimension<Law>;
  constexpr std::size_t springs = D::loads.size();
  const Law law(o.parameters);
  const bool eq12_of_rows = o.rnb.kind == RnbSource::Kind::eq12;
  const ConstantStrength<double> constant(eq12_of_rows ? 0.0 : o.rnb.value);
  const Eq12InForm<double> eq12(o.rnb.form);
  typename Law::State state{};
  if (!o.unbonded) Law::install_bond(state);
  typename D::Ledger ledger;
  const std::vector<contact_path::Column>& columns = contact_path::columns(D::number);

  std::string out;
  for (const auto& c : columns) out += std::string(c.name) + ",";
  for (const char* name : D::loads) out += std::string(name) + ",";
  out += "rnb,bonded,failure,e_strain";
  for (const char* name : D::tallies) out += std::string(",") + name;
  out += ",work\n";
  PathRow previous;  // the contact starts at zero displacement and zero force
  std::array<double, springs> force{}, dq{};
  double work = 0;
  for (const PathRow& row : path) {
    std::size_t k = 0;
    for (const auto& c : columns)
      if (c.stiffness) dq[k++] = row.*c.field - previous.*c.field;
    StepContext<double> step;
    step.rnb = eq12_of_rows ? eq12(row.eps) : constant();  // R_nb: once per step
    const std::array<double, springs> next = D::load(law.update(state, D::increment(row, dq), step, ledger));
    // Trapezoid rule along the path: the work of this step at the mean of the loads before and after it.
    double step_work = 0;
    for (std::size_t i = 0; i < springs; ++i) step_work += (force[i] + next[i]) * dq[i];
    work += 0.5 * step_work;
    force = next;
    previous = row;
    std::array<std::pair<const char*, double>, springs + D::tallies.size() + 2> results;
    k = 0;
    for (std::size_t i = 0; i < springs; ++i) results[k++] = {D::loads[i], next[i]};
    results[k++] = {"e_strain", law.stored_energy(state)};
    const auto tally = D::tally(ledger);
    for (std::size_t i = 0; i < tally.size(); ++i) results[k++] = {D::tallies[i], tally[i]};
    results[k++] = {"work", work};
    for (const auto& [name, value] : results)
      if (!std::isfinite(value)) {
        std::fprintf(stderr, "contact_path: %s: line %d: the result %s = %g is not finite; nothing printed\n",
                     source.c_str(), row.line, name, value);
        return 3;
      }
    const auto number = [&](double value) {
      char text[32];
      std::snprintf(text, sizeof text, "%.10g", value);
      out += text;
    };
    for (const auto& c : columns) number(row.*c.field), out += ',';
    for (const double load : next) number(load), out += ',';
    number(step.rnb);
    out += Law::bonded(state) ? ",1," : ",0,";
    out += to_string(Law::failure(state));
    for (std::size_t i = springs; i < results.size(); ++i) out += ',', number(results[i].second);
    out += '\n';
  }
  if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "contact_path: cannot write the output: %s\n", std::strerror(errno));
    return 1;
  }
  return 0;
}

/// Calls f(law) for the law of the dimension and the parts named in `o` (each composition compiled once;
/// no dashpots).
template <class F>
auto with_law(const Options& o, F&& f) {
  if (o.dimension == 3)
    return NormalParts::visit(o.parts.normal, [&](auto normal) {
      return microcontact::spatial::TangentialParts::visit(o.parts.tangential, [&](auto tangential) {
        using TwistingParts = contact_path::TwistingPartsWith<typename decltype(tangential)::template part<double>>;
        return microcontact::spatial::RollingParts::visit(o.parts.rolling, [&](auto rolling) {
          return TwistingParts::visit(o.parts.twisting, [&](auto twisting) {
            using Law =
                spatial::ContactLaw<double, decltype(normal)::template part, decltype(tangential)::template part,
                                    decltype(rolling)::template part, decltype(twisting)::template part>;
            return f(Law(o.parameters));
          });
        });
      });
    });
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
  return with_law(o, [](const auto& law) { return Dimension<std::decay_t<decltype(law)>>::stiffness(law); });
}

/// The input's name in messages: `<stdin>` for "-", else the path with its control bytes escaped.
std::string source_name(const std::string& path) {
  if (path == "-") return "<stdin>";
  const std::string q = contact_path::quote(path, 0);
  return q.substr(1, q.size() - 2);
}

std::vector<PathRow> read_input(const std::string& path, const contact_path::Stiffness& k, int dimension) {
  const std::string source = source_name(path);
  if (path == "-") return contact_path::read_path(std::cin, source, k, dimension);
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw contact_path::input_error("cannot read '" + source + "': it is a directory");
  std::ifstream file(path);
  if (!file) throw contact_path::input_error("cannot open '" + source + "': " + std::strerror(errno));
  return contact_path::read_path(file, source, k, dimension);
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
    path = read_input(options.path, stiffness_of(options), options.dimension);  // the law checks what its parts derive
  } catch (const invalid_parameter& e) {
    std::fprintf(stderr, "contact_path: --%s: %s\n", e.name().c_str(), e.what());
    return 2;
  } catch (const contact_path::input_error& e) {
    std::fprintf(stderr, "contact_path: %s\n", e.what());
    return 2;
  }
  return dispatch(options, path, source_name(options.path));
}
