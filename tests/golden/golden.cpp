// Golden responses: every composition of the parts (48 laws, double) driven along every bundled
// path of examples/contact_path/paths, compared with the stored CSV files of this folder within
// 4 ulp. A regression guard, not a proof: it fails when a rewrite (for speed, say) changes an
// answer, which the law tests may not notice. After a deliberate change of behaviour, regenerate
// the files (`golden write tests/golden`), look at the diff, and say why in the commit.
//   golden check DIR   compare with DIR/<path>.csv; prints "N passed, N failed" and fails on any mismatch
//   golden write DIR   write DIR/<path>.csv
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "law_test_support.hpp"
#include "path_csv.hpp"

namespace {

using namespace microcontact;
using Row = std::vector<double>;

const char* const paths[] = {"cyclic_shear",     "demo",           "eq12_strain_sweep",
                             "rolling_to_break", "shear_to_break", "tension_to_break"};
const char* const header = "law,row,fn,fs,m,bonded,failure,stored,slip,rolling,damping,bond,exchange";

/// One law along one path: the contact starts at rest with its bond installed; R_nb is Eq. 12 of the
/// path's strain where the path has one, else 10 kN. Velocities are the increments over dt = 1e-7 s.
template <class Law>
std::vector<Row> drive(const std::vector<contact_path::PathRow>& path, bool eq12) {
  law_test::DrivenContact<Law> c;
  const Eq12Strength<double> strength;
  std::vector<Row> rows;
  for (const auto& p : path) {
    c.step.rnb = eq12 ? strength(p.eps) : 1e4;
    const Response<double> r = c.move_to({p.un, p.us, p.theta});
    const EnergyLedger<double>& l = c.ledger;
    rows.push_back({r.fn, r.fs, r.m, double(c.law.bonded(c.state)), double(int(c.law.failure(c.state))),
                    c.law.stored_energy(c.state), l.slip, l.rolling, l.damping, l.bond_total(), l.exchange});
  }
  return rows;
}

/// normal/tangential/rolling/damping, e.g. "bonded/bonded/simplified/none".
template <class Law>
std::string short_name() {
  return std::string(Law::NormalPart::name) + "/" + Law::TangentialPart::name + "/" + Law::RollingPart::name + "/" +
         Law::DampingPart::name;
}

/// Every composition along one path, as "law name, row index, values" lines.
template <class... Laws>
std::vector<std::pair<std::string, std::vector<Row>>> drive_all(std::tuple<Laws...>*,
                                                                const std::vector<contact_path::PathRow>& path,
                                                                bool eq12) {
  return {{short_name<Laws>(), drive<Laws>(path, eq12)}...};
}

bool close(double a, double b) {
  if (a == b) return true;
  const double scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) <= 4 * (std::nextafter(scale, INFINITY) - scale);
}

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
    const auto results = drive_all(static_cast<law_test::AllCompositions<double>*>(nullptr), path, eq12);
    const std::string file = dir + "/" + name + ".csv";
    if (write) {
      std::ofstream out(file);
      out << header << '\n';
      for (const auto& [law, rows] : results)
        for (std::size_t k = 0; k < rows.size(); ++k) {
          out << law << ',' << k;
          char number[32];
          for (double v : rows[k]) std::snprintf(number, sizeof number, ",%.17g", v), out << number;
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
        bool same = fields.size() == rows[k].size() + 2 && fields[0] == law && fields[1] == std::to_string(k);
        for (std::size_t f = 0; same && f < rows[k].size(); ++f) {
          same = close(std::strtod(fields[f + 2].c_str(), nullptr), rows[k][f]);
          if (!same && mismatches < 5)
            std::fprintf(stderr, "%s:%d: %s row %zu, column %s: stored %s, now %.17g\n", file.c_str(), line_number,
                         law.c_str(), k, split(header)[f + 2].c_str(), fields[f + 2].c_str(), rows[k][f]);
        }
        if (!same && fields.size() != rows[k].size() + 2 && mismatches < 5)
          std::fprintf(stderr, "%s:%d: expected %s row %zu\n", file.c_str(), line_number, law.c_str(), k);
        mismatches += same ? 0 : 1;
      }
    std::printf("%s: %s (%d of %zu rows differ)\n", name, mismatches ? "FAILED" : "passed", mismatches,
                results.size() * path.size());
    (mismatches ? failed : passed) += 1;
  }
  if (!write) std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
