// The packing of the LAMMPS tests and benchmark (docs/performance.md, "pair_style microcontact in LAMMPS"):
//   lammps_packing generate DIR [COLUMNS ROWS]   writes DIR/packing.data and DIR/settings.lmp (pair_coeff mapping);
//                                                the lattice 150 x 140 unless COLUMNS x ROWS (ROWS even) is given
//   lammps_packing compare DATA N DUMP   our forces after N steps of the prescribed motion against a LAMMPS
//                                        dump (write_dump custom id fx fy tqz, sorted by id)
#include "packing.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace microcontact;
using namespace microcontact::lammps::packing;
using Law = RollingFrictionContactd;

/// LAMMPS's pair granular for one type pair, mapped onto our law (n points from j to i in LAMMPS):
///   hooke kn 0                   F_n = kn delta                        -> kn = K_n
///   tangential linear_history    F_s = -kt xi, |F_s| <= mu F_n        -> kt = K_s, same mu, xgammat = 0
///   rolling sds                  M = R_eff |F_r|, F_r = -k_roll psi,  psi = R_eff int (w_i - w_j) dt in 2D,
///                                |F_r| <= mu_roll F_n                 -> M = k_roll R_eff^2 theta: k_roll =
///                                K_r / R_eff^2 = K_n B^2 / (12 R_eff^2), mu_roll = B / (6 R_eff)
///   damping velocity, every damping coefficient 0 (ours: NoDamping).
void write_lammps_settings(const std::string& path, const Scene& s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  const Parameters<double>& p = s.law;
  std::fprintf(f,
               "# microcontact RollingFrictionContactd as LAMMPS pair granular (examples/hosts/lammps/packing.cpp)\n");
  std::fprintf(f, "pair_style granular\n");
  for (int a = 1; a <= s.types(); ++a) {
    for (int b = a; b <= s.types(); ++b) {
      const double ra = s.type_radius(a), rb = s.type_radius(b);
      const double reff = ra * rb / (ra + rb);
      const double k_roll = p[parameters::kn] * p[parameters::width] * p[parameters::width] / (12.0 * reff * reff);
      const double mu_roll = p[parameters::width] / (6.0 * reff);
      std::fprintf(f,
                   "pair_coeff %d %d hooke %.17g 0 tangential linear_history %.17g 0 %.17g "
                   "rolling sds %.17g 0 %.17g damping velocity\n",
                   a, b, p[parameters::kn], p[parameters::ks], p[parameters::mu], k_roll, mu_roll);
    }
  }
  std::fprintf(f, "timestep %.17g\nneighbor %.17g bin\n", s.dt, s.skin);
  std::fclose(f);
}

int generate_command(const std::string& dir, const Scene& scene) {
  const Packing packing = generate(scene);
  write_lammps_data(dir + "/packing.data", packing, scene.types());
  write_lammps_settings(dir + "/settings.lmp", scene);
  const Packing back = read_lammps_data(dir + "/packing.data");
  ForceLoop<Law> loop(back, build_pairs(back, scene.skin), Law(scene.law), scene.dt);
  loop.compute();
  double sum = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < loop.states().size(); ++k) {
    const double overlap = loop.states()[k].fn / scene.law[parameters::kn];
    sum += overlap;
    largest = std::max(largest, overlap);
  }
  std::printf("disks %zu\nbox_m %.6g %.6g\npairs %zu\ncontacts %zu\ncoordination %.3f\n", back.disks.size(), back.lx,
              back.ly, loop.pairs().size(), loop.contacts(), 2.0 * double(loop.contacts()) / double(back.disks.size()));
  std::printf("mean_overlap_over_r0 %.3g\nmax_overlap_over_r0 %.3g\n", sum / double(loop.contacts()) / scene.radius,
              largest / scene.radius);
  return 0;
}

struct DumpRow {
  Vector2d force = Vector2d::Zero();
  double torque = 0.0;
};

std::vector<DumpRow> read_dump(const std::string& path, std::size_t atoms) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  if (line != "ITEM: ATOMS id fx fy tqz") throw std::runtime_error(path + ": expected 'ITEM: ATOMS id fx fy tqz'");
  std::vector<DumpRow> rows(atoms);
  std::vector<bool> seen(atoms, false);
  std::size_t id;
  DumpRow r;
  while (in >> id >> r.force.x() >> r.force.y() >> r.torque) {
    if (id < 1 || id > atoms || seen[id - 1]) throw std::runtime_error(path + ": bad or repeated id");
    rows[id - 1] = r;
    seen[id - 1] = true;
  }
  for (bool s : seen)
    if (!s) throw std::runtime_error(path + ": missing atoms");
  return rows;
}

/// max and rms over disks of |ours - theirs| / mean |theirs| (absolute when mean |theirs| is 0).
template <class Difference, class Magnitude>
void report(const char* what, std::size_t n, Difference difference, Magnitude magnitude) {
  double mean = 0.0, largest = 0.0, squares = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mean += magnitude(k);
    largest = std::max(largest, difference(k));
    squares += difference(k) * difference(k);
  }
  mean /= double(n);
  const double scale = mean > 0.0 ? mean : 1.0;
  std::printf(" %s_mean %.4g %s_max_rel %.3g %s_rms_rel %.3g", what, mean, what, largest / scale, what,
              std::sqrt(squares / double(n)) / scale);
}

int compare_command(const std::string& data, int steps, const std::string& dump) {
  const Scene scene;
  Packing packing = read_lammps_data(data);
  if (steps == 0) {  // LAMMPS's run 0 updates no history: our increments must be zero too
    for (auto& d : packing.disks) {
      d.velocity.setZero();
      d.spin = 0.0;
    }
  }
  const std::vector<DumpRow> lammps = read_dump(dump, packing.disks.size());
  const std::vector<Pair> pairs = build_pairs(packing, scene.skin);
  for (Kinematics kinematics : {Kinematics::library, Kinematics::lammps}) {
    ForceLoop<Law> loop(packing, pairs, Law(scene.law), scene.dt, kinematics);
    if (steps == 0) loop.compute();    // LAMMPS's run 0: the forces at step 0
    for (int k = 0; k < steps; ++k) {  // LAMMPS's run N: x += dt v, then forces with history update
      loop.advance();
      loop.compute();
    }
    if (loop.max_displacement() >= 0.5 * scene.skin)
      throw std::runtime_error("the motion left the pair list (displacement >= skin / 2): shorten the run");
    std::size_t sliding = 0, rolling = 0;
    for (const auto& s : loop.states()) {
      if (s.fn <= 0.0) continue;
      sliding += std::abs(s.fs) >= scene.law[parameters::mu] * s.fn * (1.0 - 1e-12);
      rolling += std::abs(s.m) >= scene.law[parameters::width] / 6.0 * s.fn * (1.0 - 1e-12);
    }
    const std::size_t n = packing.disks.size();
    std::printf("steps %d kinematics %s contacts %zu sliding %zu rolling_at_limit %zu", steps,
                kinematics == Kinematics::library ? "library" : "lammps", loop.contacts(), sliding, rolling);
    report(
        "force", n, [&](std::size_t k) { return (loop.force()[k] - lammps[k].force).norm(); },
        [&](std::size_t k) { return lammps[k].force.norm(); });
    report(
        "torque", n, [&](std::size_t k) { return std::abs(loop.torque()[k] - lammps[k].torque); },
        [&](std::size_t k) { return std::abs(lammps[k].torque); });
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "generate" && argc == 3) return generate_command(argv[2], Scene{});
    if (command == "generate" && argc == 5) {
      Scene scene;
      scene.columns = std::atoi(argv[3]);
      scene.rows = std::atoi(argv[4]);
      return generate_command(argv[2], scene);
    }
    if (command == "compare" && argc == 5) return compare_command(argv[2], std::atoi(argv[3]), argv[4]);
    std::fprintf(stderr, "usage: %s generate DIR [COLUMNS ROWS] | compare DATA STEPS DUMP\n", argv[0]);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lammps_packing: %s\n", e.what());
    return 1;
  }
}
