// Golden responses: the compositions of the parts that covered() names (double) driven along every bundled
// path of examples/apps/contact_path/paths, as contact_path reads them, compared with the stored CSV files of
// this folder. A regression guard, not a proof: it fails when a rewrite (for speed, say) changes an
// answer, which the law tests may not notice. After a deliberate change of behaviour, regenerate the
// files (`microcontact_golden write tests/contact_path/golden`), look at the diff, and say why in the
// commit.
//   golden check DIR   compare with DIR/<path>.csv; prints "N passed, N failed" and fails on any mismatch
//   golden write DIR   write DIR/<path>.csv
// A file holds the rows of each law in path order; only a law's first row names it, the others leave
// the law field empty. Values are stored to 9 significant digits and must agree to 1e-8 of the larger
// magnitude: that is twice the rounding of the stored digits, far above the few ulp (1e-16) by which a
// reordered sum or another compiler may move a result, and far below any change of behaviour worth the
// name (a force, energy or failure that differs in the eighth digit). Zeros and flags are exact.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "microcontact/microcontact.hpp"
#include "path_csv.hpp"

namespace {

using namespace microcontact;
using Row = std::vector<double>;

const char* const paths[] = {"cyclic_shear",     "demo",           "eq12_strain_sweep",
                             "rolling_to_break", "shear_to_break", "tension_to_break"};
const char* const header = "law,fn,fs,m,bonded,failure,stored,slip,rolling,damping,bond,exchange";
constexpr double tolerance = 1e-8;  ///< relative; the files hold 9 significant digits

/// One law along one path: the contact starts at rest with its bond installed; R_nb is Eq. 12 of the
/// path's strain where the path has one, else 10 kN. Velocities are the increments over dt = 1e-7 s,
/// the effective mass is 1 g.
template <class Law>
std::vector<Row> drive(const std::vector<contact_path::PathRow>& path, bool eq12) {
  const Law law;
  typename Law::State state{};
  law.install_bond(state);
  EnergyLedger<double> l;
  const Eq12Strength<double> strength;
  StepContext<double> step{1e-7, 1e4};
  contact_path::PathRow at;
  std::vector<Row> rows;
  for (const auto& p : path) {
    step.rnb = eq12 ? strength(p.eps) : 1e4;
    Increment<double> in;
    in.overlap = p.un;
    in.d_shear = p.us - at.us;
    in.d_rotation = p.theta - at.theta;
    in.normal_velocity = (p.un - at.un) / step.dt;
    in.shear_velocity = in.d_shear / step.dt;
    in.effective_mass = 1e-3;
    const Response<double> r = law.update(state, in, step, l);
    at = p;
    rows.push_back({r.fn, r.fs, r.m, double(law.bonded(state)), double(int(law.failure(state))),
                    law.stored_energy(state), l.slip, l.rolling, l.damping, l.bond_total(), l.exchange});
  }
  return rows;
}

/// The compositions that golden data holds: every part of every slot with the other slots at one of two
/// bases, the paper's law and an unbonded law with dashpots. The data grows with the sum of the lists'
/// sizes, not their product, and every part still meets a bonded and an unbonded neighbour.
bool covered(const std::array<std::string, 4>& law) {
  const std::array<std::array<const char*, 4>, 2> bases{
      {{"bonded", "bonded", "simplified", "none"}, {"linear", "coulomb", "plastic", "viscous"}}};
  for (const auto& base : bases) {
    int differs = 0;
    for (std::size_t slot = 0; slot < 4; ++slot) differs += law[slot] != base[slot];
    if (differs <= 1) return true;
  }
  return false;
}

/// The covered compositions along one path, named normal/tangential/rolling/damping (e.g.
/// "bonded/bonded/simplified/none"), in the order of the library's part lists.
std::vector<std::pair<std::string, std::vector<Row>>> drive_all(const std::vector<contact_path::PathRow>& path,
                                                                bool eq12) {
  std::vector<std::pair<std::string, std::vector<Row>>> results;
  const auto names = [](const std::string& joined) {
    std::vector<std::string> list;
    std::stringstream s(joined);
    for (std::string name; std::getline(s, name, '|');) list.push_back(name);
    return list;
  };
  for (const auto& n : names(NormalParts::names()))
    for (const auto& t : names(TangentialParts::names()))
      for (const auto& r : names(RollingParts::names()))
        for (const auto& d : names(DampingParts::names()))
          if (covered({n, t, r, d}))
            results.emplace_back(
                n + "/" + t + "/" + r + "/" + d, NormalParts::visit(n, [&](auto normal) {
                  return TangentialParts::visit(t, [&](auto tangential) {
                    return RollingParts::visit(r, [&](auto rolling) {
                      return DampingParts::visit(d, [&](auto damping) {
                        return drive<
                            ContactLaw<double, decltype(normal)::template part, decltype(tangential)::template part,
                                       decltype(rolling)::template part, decltype(damping)::template part>>(path, eq12);
                      });
                    });
                  });
                }));
  return results;
}

bool close(double a, double b) { return a == b || std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b)); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  return fields;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "check") != 0 && std::strcmp(argv[1], "write") != 0)) {
    std::fprintf(stderr, "usage: golden check|write DIR\n");
    return 2;
  }
  const bool write = std::strcmp(argv[1], "write") == 0;
  const std::string dir = argv[2];
  int passed = 0, failed = 0;
  for (const char* name : paths) {
    const std::string source = std::string(CONTACT_PATHS) + "/" + name + ".csv";
    std::ifstream in(source);
    const microcontact::BondedContactd law;  // Table 3: the stiffnesses the rows are checked against
    const auto path =
        contact_path::read_path(in, source, {law.normal_stiffness(), law.shear_stiffness(), law.rolling_stiffness()});
    const bool eq12 = std::strcmp(name, "eq12_strain_sweep") == 0;
    const auto results = drive_all(path, eq12);
    const std::string file = dir + "/" + name + ".csv";
    if (write) {
      std::ofstream out(file);
      out << header << '\n';
      for (const auto& [law, rows] : results)
        for (std::size_t k = 0; k < rows.size(); ++k) {
          out << (k == 0 ? law : "");
          char number[32];
          for (double v : rows[k]) std::snprintf(number, sizeof number, ",%.9g", v), out << number;
          out << '\n';
        }
      if (!out) {
        std::fprintf(stderr, "golden: cannot write %s\n", file.c_str());
        return 1;
      }
      std::printf("wrote %s\n", file.c_str());
      continue;
    }
    std::ifstream stored(file);
    std::string line;
    if (!std::getline(stored, line) || line != header) {
      std::fprintf(stderr, "golden: %s: missing, or not the header '%s'\n", file.c_str(), header);
      return 1;
    }
    int mismatches = 0, line_number = 1;
    for (const auto& [law, rows] : results)
      for (std::size_t k = 0; k < rows.size(); ++k) {
        ++line_number;
        const auto fields = std::getline(stored, line) ? split(line) : std::vector<std::string>{};
        bool same = fields.size() == rows[k].size() + 1 && fields[0] == (k == 0 ? law : "");
        for (std::size_t f = 0; same && f < rows[k].size(); ++f) {
          same = close(std::strtod(fields[f + 1].c_str(), nullptr), rows[k][f]);
          if (!same && mismatches < 5)
            std::fprintf(stderr, "%s:%d: %s row %zu, column %s: stored %s, now %.17g\n", file.c_str(), line_number,
                         law.c_str(), k, split(header)[f + 1].c_str(), fields[f + 1].c_str(), rows[k][f]);
        }
        if (!same && (fields.size() != rows[k].size() + 1 || fields[0] != (k == 0 ? law : "")) && mismatches < 5)
          std::fprintf(stderr, "%s:%d: expected %s row %zu%s\n", file.c_str(), line_number, law.c_str(), k,
                       k == 0 ? ", named" : ", the law field empty");
        mismatches += same ? 0 : 1;
      }
    std::printf("%s: %s (%d of %zu rows differ)\n", name, mismatches ? "FAILED" : "passed", mismatches,
                results.size() * path.size());
    (mismatches ? failed : passed) += 1;
  }
  if (!write) std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
