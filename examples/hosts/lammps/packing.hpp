/// @brief The 2D packing of the LAMMPS tests and benchmark: generator, LAMMPS data file, pair list and the library's
/// own force loop on it, which the tests set against the pair style (docs/performance.md, docs/lammps.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lammps_data.hpp"
#include "microcontact/microcontact.hpp"

namespace microcontact::lammps::packing {

using Vector2d = Vector2<double>;

/// The scene, the same for both codes: a jittered hexagonal lattice of three disk sizes, a little denser
/// than touching, so that about 4 of the 6 lattice neighbours of a disk overlap. Every disk gets a constant
/// velocity and spin (the prescribed motion that builds the tangential and rolling histories).
struct Scene {
  int columns = 150;              ///< disks per lattice row
  int rows = 140;                 ///< lattice rows (even: the box is periodic)
  double radius = 1e-3;           ///< r0, m
  double polydispersity = 0.002;  ///< radii r0 (1 - p), r0, r0 (1 + p): LAMMPS types 1, 2, 3
  double compression = 7.5e-4;    ///< lattice spacing a = 2 r0 (1 - compression)
  double jitter = 0.003;          ///< each coordinate moves by up to jitter * r0 (uniform)
  double density = 2650.0;        ///< kg/m^3 (LAMMPS masses: spheres; no force here depends on them)
  double speed = 5e-4;            ///< each velocity component is uniform in [-speed, speed], m/s
  double spin = 0.5;              ///< each spin is uniform in [-spin, spin], rad/s
  double dt = 1e-6;               ///< time step, s
  double skin = 1e-4;             ///< neighbour-list skin, m
  std::uint64_t seed = 20180419;  ///< seed of the deterministic generator
  Parameters<double> law{};       ///< K_n = K_s = 620 MN/m, mu = 0.3, B = 0.4 mm (Table 3 defaults)

  int types() const noexcept { return 3; }
  double type_radius(int type) const noexcept { return radius * (1.0 + polydispersity * double(type - 2)); }
};

/// Disks with LAMMPS ids 1..N (index = id - 1) in a periodic box [0, lx) x [0, ly).
struct Packing {
  double lx = 0.0;
  double ly = 0.0;
  std::vector<int> type;
  std::vector<Disk<double>> disks;
  std::vector<double> density;
};

namespace detail {
/// splitmix64: a fixed, portable stream (std distributions differ between standard libraries).
struct Random {
  std::uint64_t state;
  std::uint64_t next() noexcept {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double symmetric() noexcept { return double(next() >> 11) * 0x1.0p-52 - 1.0; }  ///< uniform in [-1, 1)
};

inline double wrap(double x, double length) noexcept {
  x = std::fmod(x, length);
  return x < 0.0 ? x + length : x;
}
}  // namespace detail

inline Packing generate(const Scene& s) {
  if (s.columns < 4 || s.rows < 4 || s.rows % 2 != 0)
    throw std::invalid_argument("the lattice needs >= 4 columns and an even number >= 4 of rows");
  const double a = 2.0 * s.radius * (1.0 - s.compression);
  const double row_height = a * std::sqrt(3.0) / 2.0;
  Packing p;
  p.lx = s.columns * a;
  p.ly = s.rows * row_height;
  detail::Random random{s.seed};
  for (int row = 0; row < s.rows; ++row) {
    for (int column = 0; column < s.columns; ++column) {
      const int type = 1 + int(random.next() % 3);
      Disk<double> d;
      d.radius = s.type_radius(type);
      const double x = (column + 0.5 + 0.5 * (row % 2)) * a + s.jitter * s.radius * random.symmetric();
      const double y = (row + 0.5) * row_height + s.jitter * s.radius * random.symmetric();
      d.position = Vector2d(detail::wrap(x, p.lx), detail::wrap(y, p.ly));
      const double vx = s.speed * random.symmetric();  // one draw per statement: a fixed order
      const double vy = s.speed * random.symmetric();
      d.velocity = Vector2d(vx, vy);
      d.spin = s.spin * random.symmetric();
      d.mass = 4.0 / 3.0 * M_PI * d.radius * d.radius * d.radius * s.density;  // LAMMPS: a sphere
      p.type.push_back(type);
      p.disks.push_back(d);
      p.density.push_back(s.density);
    }
  }
  return p;
}

/// LAMMPS data file, atom_style sphere, with a Velocities section (formats::lammps_sphere_data): every number with
/// 17 significant digits, so both codes read the same doubles.
inline void write_lammps_data(const std::string& path, const Packing& p, int types) {
  formats::SphereData data;
  data.title = "microcontact packing (examples/hosts/lammps/packing.hpp)";
  data.types = types;
  data.xhi = p.lx, data.yhi = p.ly;  // from 0
  data.zlo = -0.5, data.zhi = 0.5;
  for (std::size_t k = 0; k < p.disks.size(); ++k) {
    const Disk<double>& d = p.disks[k];
    data.atoms.push_back({p.type[k], 2.0 * d.radius, p.density[k], d.position.x(), d.position.y(), d.velocity.x(),
                          d.velocity.y(), d.spin});
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  const bool written = std::fputs(formats::lammps_sphere_data(data).c_str(), f) >= 0;
  if (std::fclose(f) != 0 || !written) throw std::runtime_error("cannot write " + path);
}

/// Reads back what write_lammps_data wrote (ids must be 1..N).
inline Packing read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Packing p;
  std::string line;
  std::size_t atoms = 0;
  auto section = [&](const char* name) {
    while (std::getline(in, line))
      if (line.rfind(name, 0) == 0) return;
    throw std::runtime_error(path + ": no section " + name);
  };
  std::getline(in, line);  // title
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
    std::istringstream words(line);
    double lo = 0, hi = 0;
    std::string w1, w2;
    if (line.find(" atoms") != std::string::npos) {
      words >> atoms;
    } else if (words >> lo >> hi >> w1 >> w2) {
      if (w1 == "xlo") p.lx = hi - lo;
      if (w1 == "ylo") p.ly = hi - lo;
    }
  }
  if (atoms == 0 || p.lx <= 0 || p.ly <= 0) throw std::runtime_error(path + ": no atoms or no box");
  p.type.assign(atoms, 0);
  p.density.assign(atoms, 0.0);
  p.disks.assign(atoms, Disk<double>{});
  auto read_rows = [&](auto&& row) {
    std::size_t seen = 0;
    while (seen < atoms && std::getline(in, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::istringstream words(line);
      std::size_t id = 0;
      words >> id;
      if (id < 1 || id > atoms) throw std::runtime_error(path + ": bad atom id in: " + line);
      row(id - 1, words);
      if (!words) throw std::runtime_error(path + ": bad row: " + line);
      ++seen;
    }
    if (seen != atoms) throw std::runtime_error(path + ": section ends early");
  };
  read_rows([&](std::size_t k, std::istringstream& w) {
    double diameter, z;
    Disk<double>& d = p.disks[k];
    w >> p.type[k] >> diameter >> p.density[k] >> d.position.x() >> d.position.y() >> z;
    d.radius = 0.5 * diameter;
    d.mass = 4.0 / 3.0 * M_PI * d.radius * d.radius * d.radius * p.density[k];
  });
  section("Velocities");
  read_rows([&](std::size_t k, std::istringstream& w) {
    double vz, wx, wy;
    Disk<double>& d = p.disks[k];
    w >> d.velocity.x() >> d.velocity.y() >> vz >> wx >> wy >> d.spin;
  });
  return p;
}

/// A neighbour pair: disk j is seen from disk i at its periodic image x_j + shift.
struct Pair {
  std::int32_t i;
  std::int32_t j;
  Vector2d shift;
};

/// All pairs closer than r_i + r_j + skin (each once, i < j, sorted), found with a cell list; like
/// LAMMPS's half neighbour list of a granular pair style. Needs a box of at least 3 cells a side.
inline std::vector<Pair> build_pairs(const Packing& p, double skin) {
  double largest = 0.0;
  for (const auto& d : p.disks) largest = std::max(largest, d.radius);
  const double reach = 2.0 * largest + skin;
  const int nx = int(p.lx / reach);
  const int ny = int(p.ly / reach);
  if (nx < 3 || ny < 3) throw std::invalid_argument("box too small for the cell list");
  auto cell_of = [&](const Vector2d& x) {
    const int cx = std::min(nx - 1, int(detail::wrap(x.x(), p.lx) / p.lx * nx));
    const int cy = std::min(ny - 1, int(detail::wrap(x.y(), p.ly) / p.ly * ny));
    return cy * nx + cx;
  };
  std::vector<std::vector<std::int32_t>> cells(std::size_t(nx) * ny);
  for (std::size_t k = 0; k < p.disks.size(); ++k) cells[cell_of(p.disks[k].position)].push_back(std::int32_t(k));
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < p.disks.size(); ++k) {
    const Disk<double>& di = p.disks[k];
    const int c = cell_of(di.position);
    for (int oy = -1; oy <= 1; ++oy) {
      for (int ox = -1; ox <= 1; ++ox) {
        const int cx = (c % nx + ox + nx) % nx;
        const int cy = (c / nx + oy + ny) % ny;
        for (std::int32_t j : cells[std::size_t(cy) * nx + cx]) {
          if (j <= std::int32_t(k)) continue;
          const Disk<double>& dj = p.disks[j];
          Vector2d d = dj.position - di.position;
          const Vector2d shift(-p.lx * std::round(d.x() / p.lx), -p.ly * std::round(d.y() / p.ly));
          d += shift;
          const double cut = di.radius + dj.radius + skin;
          if (d.squaredNorm() < cut * cut) pairs.push_back({std::int32_t(k), j, shift});
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return pairs;
}

/// The contact kinematics. The library's (disk_disk) take the contact point, the middle of the overlap, for the
/// slip velocity and for the torque (arms r - u_n / 2). LAMMPS's pair granular applies the tangential force there
/// too, but its slip velocity uses the radii r: a rigidly turning overlapped pair slips at u_n w (not objective).
enum class Kinematics { library, lammps };

/// The host of the comparison: constant velocities (LAMMPS's fix nve/noforce: x += dt v, v and spin untouched),
/// one contact state per neighbour pair (reset when the pair does not touch, like LAMMPS's neighbour history),
/// and per-disk force and torque sums from disk_disk, the law's update and pair_load.
template <class Law>
class ForceLoop {
 public:
  ForceLoop(Packing packing, std::vector<Pair> pairs, const Law& law, double dt,
            Kinematics kinematics = Kinematics::library)
      : disks_(std::move(packing.disks)),
        pairs_(std::move(pairs)),
        states_(pairs_.size()),
        force_(disks_.size(), Vector2d::Zero()),
        torque_(disks_.size(), 0.0),
        law_(law),
        dt_(dt),
        kinematics_(kinematics) {
    for (const auto& d : disks_) start_.push_back(d.position);
  }

  /// Moves every disk by dt times its velocity.
  void advance() noexcept {
    for (auto& d : disks_) d.position += dt_ * d.velocity;
  }

  /// Forces and torques of all pairs at the current positions; advances every touching contact by one step.
  void compute() noexcept {
    std::fill(force_.begin(), force_.end(), Vector2d::Zero());
    std::fill(torque_.begin(), torque_.end(), 0.0);
    std::size_t touching = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const Pair& pair = pairs_[k];
      const Disk<double>& di = disks_[pair.i];
      Disk<double> dj = disks_[pair.j];
      dj.position += pair.shift;
      const double reach = di.radius + dj.radius;
      if ((dj.position - di.position).squaredNorm() >= reach * reach) {
        states_[k] = State{};
        continue;
      }
      ++touching;
      ContactGeometry<double> g = disk_disk(di, dj, dt_);
      if (kinematics_ == Kinematics::lammps) {  // slip velocity with the radii as arms
        g.increment.shear_velocity += 0.5 * g.increment.overlap * (di.spin + dj.spin);
        g.increment.d_shear = g.increment.shear_velocity * dt_;
      }
      const Response<double> r = law_.update(states_[k], g.increment, step_);
      const PairLoad<double> load = pair_load(g, r);
      force_[pair.i] += load.force_i;
      force_[pair.j] -= load.force_i;
      torque_[pair.i] += load.torque_i;
      torque_[pair.j] += load.torque_j;
    }
    contacts_ = touching;
  }

  /// Largest distance a disk has moved since the pair list was built, m (the list holds while it is < skin / 2).
  double max_displacement() const noexcept {
    double largest = 0.0;
    for (std::size_t k = 0; k < disks_.size(); ++k)
      largest = std::max(largest, (disks_[k].position - start_[k]).norm());
    return largest;
  }

  using State = typename Law::State;
  const std::vector<Vector2d>& force() const noexcept { return force_; }
  const std::vector<double>& torque() const noexcept { return torque_; }
  const std::vector<State>& states() const noexcept { return states_; }
  const std::vector<Pair>& pairs() const noexcept { return pairs_; }
  std::size_t contacts() const noexcept { return contacts_; }  ///< touching pairs in the last compute()
  const Law& law() const noexcept { return law_; }

 private:
  std::vector<Disk<double>> disks_;
  std::vector<Vector2d> start_;
  std::vector<Pair> pairs_;
  std::vector<State> states_;
  std::vector<Vector2d> force_;
  std::vector<double> torque_;
  Law law_;
  StepContext<double> step_{};
  double dt_;
  Kinematics kinematics_;
  std::size_t contacts_ = 0;
};

}  // namespace microcontact::lammps::packing
