/// @brief --export-lammps DIR: the prepared sample (after stage 4, before shearing) as a LAMMPS data file and the
/// run's settings as LAMMPS variables, for examples/hosts/lammps/in.biaxial.lmp (docs/lammps.md).
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "appendf.hpp"
#include "lammps_data.hpp"
#include "manifest.hpp"
#include "options.hpp"
#include "paths.hpp"
#include "sample_box.hpp"
#include "text_file.hpp"

namespace biaxial {

/// The disks and walls when the shearing starts, copied so that they can be written once the run knows its rates.
struct LammpsSample {
  struct Disk {
    double x, y, vx, vy, spin, radius, density;
  };
  std::vector<Disk> disks;
  double left = 0, right = 0, bottom = 0, top = 0;  ///< wall positions, m

  template <class World>
  static LammpsSample of(const World& world) {
    LammpsSample s;
    const auto& p = world.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      s.disks.push_back({double(p.x[i]), double(p.y[i]), double(p.vx[i]), double(p.vy[i]), double(p.spin[i]),
                         double(p.radius[i]), double(p.density[i])});
    const auto& w = world.walls();
    s.left = double(w[biaxial::left].point.x()), s.right = double(w[biaxial::right].point.x());
    s.bottom = double(w[biaxial::bottom].point.y()), s.top = double(w[biaxial::top].point.y());
    return s;
  }
};

/// A number with every bit, as the data file's.
inline std::string fixed17(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

/// What in.biaxial.lmp needs besides the disks: the laws, the step and the walls' motion of this run.
struct LammpsRun {
  std::string pair;             ///< pair_style microcontact's arguments for the run's law (lammps_pair_arguments)
  double wall_kn = 0;           ///< N/m, the frictionless wall spring
  double dt = 0;                ///< s
  double platen_speed = 0;      ///< m/s, each platen, inward
  double strain_rate = 0;       ///< 1/s
  double confining = 0;         ///< Pa, the side walls' target
  double servo_max_speed = 0;   ///< m/s
  double servo_relaxation = 0;  ///< the servo gain's alpha
  double damping = 0;           ///< Cundall's alpha
  double strain_end = 0;
};

/// pair_style microcontact's arguments for the law of the run: its parts by name, then every parameter its
/// parts declare, by name, with its value; R_nb as --rnb gave it, Eq. 12 of the axial strain v_strain of
/// in.biaxial.lmp.
template <class Law>
std::string lammps_pair_arguments(const microcontact::Parameters<typename Law::Scalar>& p,
                                  const microcontact::RnbSource& rnb) {
  std::string args = "normal " + std::string(Law::NormalPart::name) + " tangential " + Law::TangentialPart::name +
                     " rolling " + Law::RollingPart::name + " damping " + Law::DampingPart::name;
  for (const microcontact::ParameterDeclaration* d : Law::reads) {
    args += std::string(" ") + d->name + " ";
    if (d->kind == microcontact::Kind::scene)
      args += rnb.kind == microcontact::RnbSource::Kind::eq12 ? rnb.text() + " v_strain" : rnb.text();
    else
      args += fixed17(double(p[*d]));
  }
  return args;
}

inline constexpr const char* lammps_manifest_name = "lammps_manifest.txt";
inline constexpr const char* lammps_kind = "biaxial lammps export";
inline constexpr std::array<const char*, 2> lammps_files{"sample.data", "sample.lmp"};

/// Checks --export-lammps DIR (resolved, resolve_path) before any work, and makes it. Refused: DIR at
/// `out` or inside it or inside a run's folder beside it (which a set replaces whole), a DIR that cannot
/// be made or written, and a sample.data, sample.lmp or manifest in it that its lammps_manifest.txt does
/// not prove this program wrote (at its size).
inline void check_export_folder(const std::string& dir, const std::string& out) {
  if (is_within(dir, out) || dir.rfind(out + ".partial-", 0) == 0)
    throw usage_error("option --export-lammps: " + dir + " is inside --out " + out +
                      " (or a run's folder beside it), which a run replaces whole with its result set: give a "
                      "folder beside it");
  const std::string why = detail::make_folders(dir);
  if (!why.empty()) throw usage_error("option --export-lammps: " + why);
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw usage_error("option --export-lammps: cannot write in " + dir + ": " + std::strerror(errno));
  const auto m = Manifest::read(dir, lammps_manifest_name, lammps_kind);
  const auto there = [&](const std::string& name) {
    struct stat st {};
    return ::lstat((dir + "/" + name).c_str(), &st) == 0;
  };
  if (!m && there(lammps_manifest_name))
    throw usage_error("option --export-lammps: " + dir + "/" + lammps_manifest_name +
                      " is kept: it is not a manifest this program wrote (choose another folder)");
  for (const char* name : lammps_files)
    if (there(name) && !(m && m->proves(dir, name)))
      throw usage_error("option --export-lammps: " + dir + "/" + name + " is kept: no " + lammps_manifest_name +
                        " of this program lists it at its size (choose another folder, or remove it)");
}

/// Writes DIR/sample.data (atom_style sphere: the box with room for the side walls to move out, the disks and
/// their half-step velocities) and DIR/sample.lmp (equal-style variables of the run, read with `include`),
/// then DIR/lammps_manifest.txt listing them (check_export_folder); each checked to the disk.
inline void write_lammps_sample(const std::string& dir, const std::string& run_id, const LammpsSample& s,
                                const LammpsRun& r) {
  using formats::appendf;
  const double width = s.right - s.left, height = s.top - s.bottom;
  double r_max = 0, r_min = s.disks.empty() ? 0 : s.disks.front().radius;
  for (const auto& d : s.disks) r_max = std::max(r_max, d.radius), r_min = std::min(r_min, d.radius);
  ::unlink((dir + "/" + lammps_manifest_name).c_str());  // its files are rewritten: a stop leaves them unproven

  formats::SphereData data;
  data.title = "biaxial sample after stage 4 (bonds not yet installed): examples/hosts/lammps/in.biaxial.lmp";
  // The side walls move out as the sample dilates: half the width of room on each side.
  data.xlo = s.left - 0.5 * width, data.xhi = s.right + 0.5 * width;
  data.ylo = s.bottom - 0.05 * height, data.yhi = s.top + 0.05 * height;
  data.zlo = -r_max, data.zhi = r_max;
  // The density column is overwritten by `set density/disc` (LAMMPS reads it as a sphere's).
  for (const auto& d : s.disks) data.atoms.push_back({1, 2 * d.radius, d.density, d.x, d.y, d.vx, d.vy, d.spin});
  plot::write_text_file(dir + "/sample.data", formats::lammps_sphere_data(data));

  std::string f = "# the biaxial run's settings for in.biaxial.lmp (SI units, 1 m thickness)\n";
  const auto var = [&f](const char* name, double v) { appendf(f, "variable %s equal %.17g\n", name, v); };
  f += "variable pair string \"" + r.pair + "\"\n";
  var("density", s.disks.empty() ? 0 : s.disks.front().density);
  var("wall_kn", r.wall_kn);
  var("dt", r.dt), var("platen_speed", r.platen_speed), var("strain_rate", r.strain_rate);
  var("confining", r.confining), var("servo_max_speed", r.servo_max_speed);
  var("servo_relaxation", r.servo_relaxation), var("local_damping", r.damping);
  var("strain_end", r.strain_end);
  var("left", s.left), var("right", s.right), var("bottom", s.bottom), var("top", s.top);
  var("width0", width), var("height0", height);
  var("skin", 0.5 * r_min);  // dem2d's neighbour-list skin
  plot::write_text_file(dir + "/sample.lmp", f);
  Manifest::of(lammps_kind, run_id, dir, {lammps_files.begin(), lammps_files.end()}).write(dir, lammps_manifest_name);
}

}  // namespace biaxial
