/// @brief One biaxial run of a law and a ledger, stage by stage: the preparation, the shearing, the outputs and the
/// run's own check (docs/biaxial.md). Included by law_unit.cpp, whose translation units each compile a share of the
/// laws --bond and --rolling offer.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "behaviour.hpp"
#include "checkpoint.hpp"
#include "conventions.hpp"
#include "dem2d/world.hpp"
#include "feasibility.hpp"
#include "lammps_export.hpp"
#include "microcontact/bond_strength.hpp"
#include "microcontact/contact_law.hpp"
#include "options.hpp"
#include "pictures.hpp"
#include "plot.hpp"
#include "preparation.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "result_set.hpp"
#include "shearing.hpp"

namespace biaxial {

namespace mc = microcontact;

/// The bonded law of --bond (bond.hpp: a bonded normal part and its tangential part) with a rolling part of
/// microcontact::RollingParts.
template <template <class> class Normal, template <class> class Tangential, template <class> class Rolling>
struct BondedWith {
  template <class T>
  using law = mc::ContactLaw<T, Normal, Tangential, Rolling>;
};

constexpr double residual_failure = 1.0;  ///< self-check: |energy residual| / E_w beyond this fails the run

inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // Linux: kB
}

inline std::string percent_tag(double strain) {
  char b[16];
  std::snprintf(b, sizeof b, "%02d", int(std::lround(100 * strain)));
  return b;
}

inline void write_plots(const Shearing& sh, double initial_energy, ResultSet& set) {
  plot::LinePlot stress{"Deviatoric stress (Fig. 12)", "axial strain (%)", "deviatoric stress (MPa)", {}, 100, 1};
  plot::Series s{"sigma_1 - sigma_3", "#1b3a8c", {}};
  for (const Row& r : sh.rows) s.points.emplace_back(r.axial_strain, r.deviatoric_stress_mpa);
  stress.series.push_back(s);
  stress.write(set.output("stress_strain.svg"));

  plot::LinePlot energy{"Energy evolution (Figs. 19-20)", "axial strain (%)", "energy (J, 1 m thickness)", {}, 100, 1};
  const std::array<std::pair<const char*, const char*>, 9> names{{{"boundary E_w", "#000000"},
                                                                  {"strain E_s", "#1f77b4"},
                                                                  {"friction E_f", "#ff7f0e"},
                                                                  {"rolling E_r", "#2ca02c"},
                                                                  {"kinetic E_k", "#9467bd"},
                                                                  {"bond E_b (tallied)", "#d62728"},
                                                                  {"damping", "#8c564b"},
                                                                  {"residual", "#7f7f7f"},
                                                                  {"E_b by Eq. 18", "#d62728"}}};
  for (std::size_t k = 0; k < names.size(); ++k) {
    plot::Series e{names[k].first, names[k].second, {}, k == 8 ? "6,4" : ""};
    for (const Row& r : sh.rows) {
      const double v[9] = {r.e_boundary,
                           r.e_strain,
                           r.e_friction,
                           r.e_rolling,
                           r.e_kinetic,
                           r.e_bond,
                           r.e_damping,
                           r.e_residual,
                           r.e_boundary + initial_energy - r.e_friction - r.e_rolling - r.e_strain - r.e_kinetic};
      e.points.emplace_back(r.axial_strain, v[k]);
    }
    energy.series.push_back(e);
  }
  energy.write(set.output("energy.svg"));

  plot::LinePlot cracks{"Microcracks (Fig. 16)", "axial strain (%)", "number of microcracks", {}, 100, 1};
  const std::array<std::pair<mc::Failure, const char*>, 4> modes{{{mc::Failure::none, "#000000"},
                                                                  {mc::Failure::tension, nullptr},
                                                                  {mc::Failure::shear, nullptr},
                                                                  {mc::Failure::rolling, nullptr}}};
  for (const auto& [mode, colour] : modes) {
    plot::Series c{mode == mc::Failure::none ? "all" : mc::to_string(mode), colour ? colour : mode_colour(mode), {}};
    for (std::size_t i = 0; i < sh.rows.size(); ++i)
      c.points.emplace_back(sh.rows[i].axial_strain, mode == mc::Failure::none
                                                         ? double(sh.rows[i].microcracks)
                                                         : double(sh.cracks_by_mode[i][std::size_t(mode)]));
    cracks.series.push_back(c);
  }
  cracks.write(set.output("microcracks_vs_strain.svg"));
}

/// The law of the run; a parameter the library refuses is named by the option that set it (the option of
/// a law's parameter has the parameter's name, but K_n comes from --eta and B may come from --beta).
template <class Law>
Law make_law(const mc::Parameters<typename Law::Scalar>& p, const Options& o) {
  try {
    return Law(p);
  } catch (const mc::invalid_parameter& e) {
    const std::string& name = e.name();
    const std::string option = name == "kn"                      ? "--eta (K_n = eta x K_s)"
                               : name == "width" && o.width == 0 ? "--beta (B = beta x the mean radius)"
                                                                 : "--" + name;
    throw usage_error("option " + option + ": " + e.what());
  }
}

/// The run's own check, after the set is in place, of what is on disk: every file at the size the
/// manifest lists, the CSV's rows as many as the run's and every value in them finite; and, with the
/// ledger, the energy residual within residual_failure of the boundary work. Returns the problem, or "".
inline std::string self_check(const ResultSet& set, const Shearing& sh, const dem2d::Energy& e, bool ledger) {
  char text[256];
  const std::string files = set.verify();
  if (!files.empty()) return files;
  const std::string csv = set.out() + "/stress_strain.csv";
  std::ifstream f(csv);
  std::size_t rows = 0;
  for (std::string line; std::getline(f, line);) {
    if (line.empty() || line[0] == '#' || line.rfind(csv_header, 0) == 0) continue;
    ++rows;
    for (std::size_t at = 0; at < line.size();) {
      char* end = nullptr;
      const double v = std::strtod(line.c_str() + at, &end);
      if (end == line.c_str() + at || !std::isfinite(v))
        return csv + ": row " + std::to_string(rows) + " holds '" + line + "'";
      at = std::size_t(end - line.c_str()) + 1;
    }
  }
  if (f.bad() || rows != sh.rows.size())
    return csv + " holds " + std::to_string(rows) + " rows, the run made " + std::to_string(sh.rows.size());
  const double residual = e.boundary > 0 ? std::abs(e.residual()) / e.boundary : 0.0;
  if (ledger && !(residual <= residual_failure)) {
    std::snprintf(text, sizeof text,
                  "the energy residual is %.3g of the boundary work, beyond %g (a stable run stays below 1e-2): "
                  "the run is not to be trusted",
                  residual, residual_failure);
    return text;
  }
  return "";
}

/// The final energies, J (dem2d::Energy; e_initial: stored and kinetic when shearing started).
inline Json energies_json(const dem2d::Energy& e, double initial_energy) {
  Json energies;
  energies.add("e_initial", initial_energy).add("e_boundary", e.boundary).add("e_strain", e.strain);
  energies.add("e_strain_rolling", e.strain_rolling).add("e_friction", e.slip).add("e_rolling", e.rolling);
  energies.add("e_kinetic", e.kinetic).add("e_bond", e.bond_total()).add("e_bond_tension", e.bond[1]);
  energies.add("e_bond_shear", e.bond[2]).add("e_bond_rolling", e.bond[3]).add("e_damping_local", e.local);
  energies.add("e_damping_viscous", e.viscous).add("e_exchange", e.exchange).add("e_residual", e.residual());
  energies.add("e_bond_paper_eq18", e.paper_bond());
  return energies;
}

/// The grading as assumed and as drawn (grading.hpp).
inline Json grading_json(const Preparation& prep) {
  Json grading;
  grading.add("assumed_curve", "P(d) = (d^q - d_min^q) / (d_max^q - d_min^q), by mass");
  grading.add("q", prep.grading.q).add("d_min_m", prep.grading.d_min).add("d_max_m", prep.grading.d_max);
  grading.add("d10_m", prep.d10).add("d30_m", prep.d30).add("d60_m", prep.d60);
  grading.add("c_u", prep.coefficients.uniformity).add("c_c", prep.coefficients.curvature);
  grading.add("c_u_kept", prep.final_coefficients.uniformity).add("c_c_kept", prep.final_coefficients.curvature);
  grading.add("radius_expansion", prep.expansion);
  return grading;
}

/// Every option that sets the run, under its declaration's key (options.hpp), with its type.
inline Json parameters_json(const Options& o) {
  Json parameters;
  detail::each_field(o, [&](const Option& option, const auto& field) {
    using F = std::decay_t<decltype(field)>;
    if (!option.sets_the_run) return;
    if constexpr (std::is_enum_v<F>)
      parameters.add(option.key(), to_string(field));
    else if constexpr (std::is_same_v<F, std::uint64_t>)
      parameters.add(option.key(), (unsigned long long)field);
    else
      parameters.add(option.key(), field);
  });
  return parameters;
}

/// How the sample failed: the curve after the peak, the cracks' densest band (4 mean diameters wide), the
/// material's dilation beside the box's, and the disks the side walls still touch (behaviour.hpp).
template <class World>
Json behaviour_json(const World& world, const Shearing& sh, const Preparation& prep, std::size_t peak) {
  using T = typename World::Scalar;
  const CurveShape shape = curve_shape(sh.rows);
  std::vector<Point2> cracks;
  for (const auto& c : world.microcracks()) {
    const auto [x, y] = detail::crack_place(world, c);
    cracks.push_back({x, y});
  }
  const std::vector<Point2> centres = disk_centres(world);
  const Band band = densest_band(cracks, centres, 4 * 2 * prep.mean_radius);
  std::vector<long> by_wall(world.walls().size(), 0);
  for (const auto& c : world.wall_contacts())
    if (world.wall_law().normal_force(c.state) > T(0)) ++by_wall[c.j];
  std::array<long, 4> touching{};  // by side: a side's segments count as its wall
  for (WallIndex s : {bottom, top, left, right})
    for (std::size_t k : side(world, s)) touching[s] += by_wall[k];
  Json behaviour;
  behaviour.add("axial_strain_at_peak", sh.rows[peak].axial_strain);
  behaviour.add("residual_share_12_15", shape.residual_share);
  behaviour.add("largest_drop_within_1pct", shape.largest_drop).add("largest_drop_from_strain", shape.drop_at_strain);
  behaviour.add("crack_band_share", band.share).add("crack_band_angle_deg", band.angle_deg);
  behaviour.add("crack_band_share_if_uniform", band.reference_share);
  behaviour.add("volumetric_strain_box", sh.rows.back().volumetric_strain);
  behaviour.add("volumetric_strain_material", 1 - occupied_area(centres, 4 * prep.mean_radius) / prep.occupied_area);
  double share = 0;  // the side walls' speed over their cap after the peak: 1 means the cap, not the servo, ruled
  for (std::size_t i = peak + 1; i < sh.rows.size(); ++i) share = std::max(share, sh.rows[i].side_wall_speed_share);
  behaviour.add("side_wall_speed_share_max", share);
  behaviour.add("side_wall_contacts", (long)(touching[left] + touching[right]));
  behaviour.add("left_wall_contacts", touching[left]).add("right_wall_contacts", touching[right]);

  return behaviour;
}

/// The laws' parameters of the run: K_n and K_s by the stiffness convention (conventions.hpp), B given or beta x the
/// mean radius of the nominal sizes, and the parts' own (options.hpp, part_parameters).
template <class T>
mc::Parameters<T> law_parameters(const Options& o, const std::vector<double>& diameters) {
  double mean_d = 0;
  for (double d : diameters) mean_d += d;
  mean_d /= double(diameters.size());
  mc::Parameters<T> p;
  const Stiffnesses k = contact_stiffnesses(o, mc::parameters::ks.default_value);
  p.set(mc::parameters::ks, T(k.ks));
  p.set(mc::parameters::kn, T(k.kn));
  p.set(mc::parameters::width, T(o.width > 0 ? o.width : o.beta * 0.5 * mean_d));
  for (const auto& [d, value] : o.parts.values) p.set(*d, T(value));
  return p;
}

template <class Law, class Ledger>
int run(const Options& o) {
  using T = typename Law::Scalar;
  const auto start = std::chrono::steady_clock::now();
  Progress progress;

  const std::vector<double> diameters = sample_diameters(o);
  const mc::Parameters<T> p = law_parameters<T>(o, diameters);
  mc::Parameters<T> wall_parameters;
  wall_parameters.set(mc::parameters::kn, p[mc::parameters::kn]);
  dem2d::Settings<T> settings;
  settings.local_damping = T(o.damping);
  using WallLaw = microcontact::FrictionlessContact<T>;
  const Law law = make_law<Law>(p, o);  // before the wall's law, which reads the same K_n
  dem2d::World<Law, WallLaw, Ledger> world(law, WallLaw(wall_parameters), settings);
  const bool resuming = !o.resume.empty();
  check_feasible(o, law, diameters, Sand::density, Sand::height);
  // Only once every parameter is valid, and before any work: the path options resolved by the kernel
  // (a resumed run's in resumed_options), the run's folder or the interrupted one it continues, the
  // LAMMPS folder. The sample for LAMMPS is the one before shearing: only a run from its start has it.
  const std::string out = resolve_path("--out", o.out, true);
  const bool exporting = !o.export_lammps.empty() && !resuming;
  const std::string export_dir = exporting ? resolve_path("--export-lammps", o.export_lammps, true) : "";
  ResultSet set(out, resuming ? read_checkpoint_header(o.resume + "/" + checkpoint_name).run_id : "", o.resume);
  try {
    if (exporting) check_export_folder(export_dir, out);
  } catch (const usage_error&) {
    set.abandon();
    throw;
  }
  for (const std::string& note : interrupted_notes(set)) progress.note(note);
  interruption::arm(set.out(), resuming ? "" : set.dir());
  if (resuming) interruption::defer();  // its checkpoint is there to resume again
  RunState state{{set.run_id(), set.out(), o.command_line, 0, fingerprint(o)}, {}, 0};
  Shearing resumed;
  if (resuming) {
    try {
      load_checkpoint(set.file(checkpoint_name), state, resumed, world);
    } catch (const dem2d::checkpoint_error& e) {
      throw usage_error(std::string("option --resume: ") + e.what());
    }
    ++state.header.resumes;
  } else {
    try {
      state.prep = prepare(world, o, diameters, progress);
    } catch (const preparation_error&) {
      set.abandon();  // nothing sheared, nothing to resume
      throw;
    }
  }
  const Preparation& prep = state.prep;
  progress.note("prepared: " + std::to_string(world.particles().size()) + " disks, " + std::to_string(prep.bonded) +
                " bonds, porosity " + std::to_string(prep.porosity) + ", coordination " +
                std::to_string(prep.coordination) + ", " + std::to_string(prep.grown) + " floating disks grown, " +
                std::to_string(prep.removed) + " removed");
  // Shearing's own step, when --prepare-dt-fraction set another for the preparation (same critical step).
  const double shearing_dt = prep.dt * (o.dt_fraction / o.preparation_dt_fraction());
  if (o.prepare_dt_fraction > 0) world.settings().time_step = T(shearing_dt);
  if (!resuming) state.initial_energy = world.energy().strain + world.energy().kinetic;
  const double initial_energy = state.initial_energy;
  const LammpsSample sample = exporting ? LammpsSample::of(world) : LammpsSample{};

  const mc::RnbSource rnb = mc::RnbSource::parse(o.rnb);  // checked by the parser
  const bool nonlinear = rnb.kind == mc::RnbSource::Kind::eq12;
  const mc::Eq12InForm<T> eq12(rnb.form);
  const mc::ConstantStrength<T> constant{T(nonlinear ? 0.0 : rnb.value)};
  const auto strength = [&](T strain) { return nonlinear ? eq12(strain) : constant(strain); };
  interruption::defer();  // a signal from here on: a checkpoint, then exit
  const Checkpoints<decltype(world)> checkpoints(set, state, world, resumed, o.checkpoint_every);
  const Shearing sh =
      shear(world, o, 2 * prep.mean_radius, Sand::density, strength, progress, std::move(resumed), checkpoints);

  {
    Shearing whole = sh;  // kept before the outputs are written: a failed write loses none of the shearing
    checkpoints.save(whole);
  }

  // Outputs, into the run's folder; summary.json and the manifest last (ResultSet::commit).
  write_csv(set.output("stress_strain.csv"), sh.rows);
  for (const Snapshot& s : sh.snapshots) {
    const std::string tag = percent_tag(s.strain);
    write_force_chains(s, set.output("force_chains_" + tag + ".svg"));
    write_microcracks(s, set.output("microcracks_" + tag + ".svg"));
  }
  write_plots(sh, initial_energy, set);

  std::size_t peak = 0;
  for (std::size_t i = 0; i < sh.rows.size(); ++i)
    if (sh.rows[i].deviatoric_stress_mpa > sh.rows[peak].deviatoric_stress_mpa) peak = i;
  const Row& last = sh.rows.back();
  const dem2d::Energy& e = sh.energy;
  const auto& modes = world.failures();
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double particles = double(world.particles().size());

  Json by_mode;
  by_mode.add("tension", (unsigned long long)modes[1]).add("shear", (unsigned long long)modes[2]);
  by_mode.add("rolling", (unsigned long long)modes[3]);
  Json at_strain;
  for (const double target : snapshot_strains()) {
    for (const Row& r : sh.rows)
      if (r.axial_strain >= target - 1e-9) {
        at_strain.add(percent_tag(target), r.microcracks);
        break;
      }
  }
  // The law as the run built it, by the library's names.
  Json law_json;
  law_json.add("law", Law::name());
  for (const mc::ParameterDeclaration* d : Law::reads) {  // every parameter the parts declare, by its name
    if (d->kind == mc::Kind::constant)
      law_json.add(d->name, double(p[*d]));
    else
      law_json.add(d->name, nonlinear ? std::string("Eq. 12 (") + mc::to_string(rnb.form) + ") at the axial strain"
                                      : rnb.text() + " N");
  }

  Json summary;
  summary.add("run_id", set.run_id()).add("resumes", (unsigned long long)state.header.resumes);
  summary.add("particles", long(particles)).add("particles_generated", prep.generated);
  summary.add("porosity_compacted", prep.porosity_compacted).add("floating_compacted", prep.floating_compacted);
  summary.add("floating", prep.floating).add("floating_grown", prep.grown).add("floating_growth_max", prep.growth_max);
  summary.add("floating_removed", prep.removed)
      .add("floating_at_bonding", prep.floating_left)
      .add("coordination_number", prep.coordination)
      .add("contacts_bonded_initial", long(prep.bonded));
  summary.add("porosity", prep.porosity).add("mean_radius_m", prep.mean_radius);
  summary.add("sample_width_m", Sand::width).add("sample_height_m", Sand::height);
  summary.add("density_kg_per_m3", Sand::density).add("thickness_m", 1.0);
  summary.add("peak_deviatoric_stress_mpa", sh.rows[peak].deviatoric_stress_mpa);
  summary.add("axial_strain_at_peak", sh.rows[peak].axial_strain);
  summary.add("deviatoric_stress_final_mpa", last.deviatoric_stress_mpa);
  summary.add("volumetric_strain_final", last.volumetric_strain);
  summary.add("microcracks_final", last.microcracks).add("microcracks_by_mode", by_mode);
  summary.add("microcracks_at_strain_percent", at_strain);
  summary.add("inertial_number_max", sh.inertial_number_max);
  summary.add("energy_residual_relative", e.boundary > 0 ? std::abs(e.residual()) / e.boundary : 0.0);
  summary.add("energies_final_j", energies_json(e, initial_energy));
  summary.add("rnb_min", sh.rnb_min).add("rnb_max", sh.rnb_max);
  summary.add("steps", (unsigned long long)sh.steps).add("steps_preparation", (unsigned long long)prep.steps);
  summary.add("dt_s", shearing_dt)
      .add("dt_preparation_s", prep.dt)
      .add("strain_rate_per_s", sh.strain_rate)
      .add("platen_speed_m_per_s", sh.platen_speed);
  summary.add("confinement_converged", prep.confined).add("confinement_unbalanced_ratio", prep.unbalanced_ratio);
  summary.add("confinement_stress_error", prep.stress_error)
      .add("confinement_steps", (unsigned long long)prep.confinement_steps);
  summary.add("wall_seconds", wall_seconds).add("preparation_seconds", prep.seconds);
  summary.add("shearing_seconds", sh.seconds);
  const double particle_steps = particles * double(std::max<std::uint64_t>(sh.steps, 1));
  summary.add("shearing_cpu_seconds", sh.cpu_seconds);
  summary.add("ns_per_particle_step", sh.seconds * 1e9 / particle_steps);
  summary.add("ns_per_particle_step_cpu", sh.cpu_seconds * 1e9 / particle_steps);
  summary.add("peak_rss_mb", peak_rss_mb());
  summary.add("behaviour", behaviour_json(world, sh, prep, peak)).add("grading", grading_json(prep));
  summary.add("parameters", parameters_json(o)).add("law", law_json);
  set.commit(summary.str());
  if (!set.left().empty()) progress.note(set.left());
  if (exporting) {
    const auto& servo = world.walls()[left].servo;
    try {
      write_lammps_sample(export_dir, set.run_id(), sample,
                          {lammps_pair_arguments<Law>(p, rnb), double(wall_parameters[mc::parameters::kn]), shearing_dt,
                           sh.platen_speed, sh.strain_rate, double(servo.target_stress), double(servo.max_speed),
                           double(servo.relaxation), o.damping, o.strain_end});
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("option --export-lammps: ") + e.what() + "; the result set is complete in " +
                               set.out());
    }
  }
  progress.note("done in " + std::to_string(int(wall_seconds)) + " s: peak " +
                std::to_string(sh.rows[peak].deviatoric_stress_mpa) + " MPa at " +
                std::to_string(100 * sh.rows[peak].axial_strain) + " %, " + std::to_string(last.microcracks) +
                " microcracks; outputs in " + set.out());
  const std::string problem = self_check(set, sh, e, o.ledger);
  if (problem.empty()) return 0;
  std::fprintf(stderr, "biaxial: self-check failed: %s; outputs kept in %s\n", problem.c_str(), set.out().c_str());
  return 3;
}

/// The run of law Law<T> (T: --scalar) with the ledger --ledger asks for.
template <template <class> class Law, class T>
int with_ledger(const Options& o) {
  if (o.ledger) return run<Law<T>, mc::EnergyLedger<double>>(o);
  return run<Law<T>, mc::NullLedger>(o);
}

}  // namespace biaxial
