#include "pair_microcontact.h"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "variable.h"

namespace LAMMPS_NS {

namespace {
const char* const history_id = "MICROCONTACT_HISTORY";
}

PairMicrocontact::PairMicrocontact(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 0;
  restartinfo = 0;              // the input names the law again after read_restart; the histories are in the fix
  one_coeff = 0;                // pair_coeff I J reaches coeff(), which says what to give: only * *
  no_virial_fdotr_compute = 1;  // newton pair off: the ghosts carry no force, so the virial is tallied per pair
  finitecutflag = 1;
}

PairMicrocontact::~PairMicrocontact() {
  const int fix = modify->find_fix(history_id);
  if (fix >= 0) static_cast<FixMicrocontactHistory*>(modify->fix[fix])->unbind();
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

namespace {
/// The keywords a law of one dimension reads and the other's does not.
std::string dimension_only(const std::string& key, bool three) {
  namespace mc = microcontact;
  const bool in2 = mc::offered_parameters().find(key) != nullptr;
  const bool in3 = key == "twisting" || mc::spatial::offered_parameters().find(key) != nullptr;
  if (three && in2 && !in3)
    return "keyword " + key + " is of the 2D laws only, and this simulation is dimension 3: leave it out (the 3D " +
           "laws' contact disc is bond_radius) or give dimension 2";
  if (!three && in3 && !in2)
    return "keyword " + key + " is of the 3D laws only, and this simulation is dimension 2: leave it out or give " +
           "dimension 3 (atom_style sphere)";
  return "";
}

/// In 3D, a slot's part must be one of those the host compiles (law_loop.h, offered3d).
template <class List>
void require_3d_part(LAMMPS_NS::Error* error, const char* slot, const std::string& name) {
  if (!List::names_a_part(name.c_str()))
    error->all(FLERR, std::string("pair_style microcontact: ") + slot + " " + name +
                          " is not offered in dimension 3: " + "give one of " + List::names() +
                          " (the other parts of the 2D laws need dimension 2)");
}
}  // namespace

void PairMicrocontact::settings(int narg, char** arg) {
  namespace mc = microcontact;
  const bool three = domain->dimension == 3;
  mc::PartNames parts;
  mc::spatial::PartNames parts3;
  mc::Parameters<double> p;
  std::vector<const mc::ParameterDeclaration*> given;
  const mc::ParameterList offered = three ? mc::spatial::offered_parameters() : mc::offered_parameters();
  const auto number = [&](int k) { return utils::numeric(FLERR, arg[k], false, lmp); };
  install_bonds_ = false;
  rnb_ = mc::parameters::rnb.default_value;
  rnb_variable_.clear();
  eq12_.reset();
  for (int k = 0; k < narg; k += 2) {
    const std::string key = arg[k];
    if (k + 1 >= narg) error->all(FLERR, "pair_style microcontact: keyword " + key + " needs a value");
    const std::string value = arg[k + 1];
    const mc::ParameterDeclaration* parameter = offered.find(key);
    const std::string refusal = dimension_only(key, three);
    if (!refusal.empty()) error->all(FLERR, "pair_style microcontact: " + refusal);
    if (key == "normal") {
      parts.normal = parts3.normal = value;
    } else if (key == "tangential") {
      parts.tangential = parts3.tangential = value;
    } else if (key == "rolling") {
      parts.rolling = parts3.rolling = value;
    } else if (key == "twisting") {
      parts3.twisting = value;
    } else if (key == "damping") {
      parts.damping = parts3.damping = value;
    } else if (parameter && std::find(given.begin(), given.end(), parameter) != given.end()) {
      error->all(FLERR, "pair_style microcontact: keyword " + key + " is given twice");
    } else if (parameter && parameter->kind == mc::Kind::scene) {
      // rnb R (N), rnb v_name (R_nb itself, N) or rnb eq12/FORM v_strain (docs/laws/bond_strength.md).
      given.push_back(parameter);
      if (value.rfind("eq12/", 0) == 0) {
        try {
          eq12_.emplace(mc::parse_eq12_form(value.substr(5)));
        } catch (const std::invalid_argument& e) {
          error->all(FLERR, std::string("pair_style microcontact: rnb ") + e.what());
        }
        if (k + 2 >= narg || std::string(arg[k + 2]).rfind("v_", 0) != 0)
          error->all(FLERR, "pair_style microcontact: rnb " + value + " needs the strain as a variable v_name");
        ++k;
      }
      const std::string v = arg[k + 1];
      if (v.rfind("v_", 0) == 0)
        rnb_variable_ = v.substr(2);
      else
        rnb_ = number(k + 1);
    } else if (parameter) {
      given.push_back(parameter);
      p.set(*parameter, number(k + 1));
    } else if (key == "cutoff") {
      cutoff_ = number(k + 1);
    } else if (key == "partners") {
      partners_ = utils::inumeric(FLERR, arg[k + 1], false, lmp);
    } else if (key == "bond") {  // as pair_modify bond install, which pair_style hybrid does not pass on
      if (value != "install") error->all(FLERR, "pair_style microcontact: bond install (not bond " + value + ")");
      install_bonds_ = true;
    } else if (key == "slip") {
      if (value != "objective" && value != "lammps")
        error->all(FLERR, "pair_style microcontact: slip objective|lammps");
      lammps_slip_ = value == "lammps";
    } else {
      error->all(FLERR, "pair_style microcontact: unknown keyword " + key);
    }
  }
  // The one policy of every host (parameters.hpp, part_list.hpp): a keyword the chosen parts do not read
  // is refused, and a value outside its declared range is an error, never clamped.
  if (three) {
    namespace offered3d = mc::lammps::offered3d;
    require_3d_part<offered3d::Normal>(error, "normal", parts3.normal);
    require_3d_part<offered3d::Tangential>(error, "tangential", parts3.tangential);
    require_3d_part<offered3d::Rolling>(error, "rolling", parts3.rolling);
    require_3d_part<offered3d::Twisting>(error, "twisting", parts3.twisting);
    require_3d_part<offered3d::Damping>(error, "damping", parts3.damping);
  }
  try {
    for (const mc::ParameterDeclaration* d : given) {
      if (three)
        mc::spatial::require_read(*d, parts3);
      else
        mc::require_read(*d, parts);
      if (d->kind == mc::Kind::constant) mc::require(*d, p[*d]);
    }
    if (rnb_variable_.empty()) mc::require(mc::parameters::rnb, rnb_);
  } catch (const std::invalid_argument& e) {
    error->all(FLERR, std::string("pair_style microcontact: ") + e.what());
  }
  if (!(cutoff_ >= 0.0)) error->all(FLERR, "pair_style microcontact: cutoff must be >= 0 m (0: a size-based list)");
  if (partners_ < 1) error->all(FLERR, "pair_style microcontact: partners must be at least 1");
  try {
    loop_ = three ? mc::lammps::make_loop(parts3, p)
                  : mc::lammps::make_loop(parts.normal, parts.tangential, parts.rolling, parts.damping, p);
  } catch (const std::exception& e) {
    error->all(FLERR, std::string("pair_style microcontact: ") + e.what());
  }
  if (install_bonds_ && !loop_->has_bond())
    error->all(FLERR, "pair_style microcontact: bond install: the law (" + loop_->name() + ") has no bonded part");
  // Made here, where the input names the pair style, its fix comes before the fixes defined later: it gives the
  // atoms their states before any of those adds or deletes atoms at the same step.
  history_ = nullptr;  // given again (after unfix too), the command takes the history fix as it finds it
  if (domain->box_exist) history();
}

FixMicrocontactHistory* PairMicrocontact::history() {
  if (modify->find_fix(history_id) < 0) {
    if (history_)  // this pair style made one, and it has gone since
      error->all(FLERR, std::string("pair_style microcontact: its contact history, fix ") + history_id +
                            ", was removed (unfix): the contact states and bonds would be lost; give the " +
                            "pair_style command again to start without them");
    std::string law = loop_->name();
    std::replace(law.begin(), law.end(), ' ', ',');
    modify->add_fix(std::string(history_id) + " all microcontact/history " + std::to_string(loop_->state_words()) +
                    " " + std::to_string(partners_) + " law " + law);
  }
  history_ = static_cast<FixMicrocontactHistory*>(modify->fix[modify->find_fix(history_id)]);
  return history_;
}

void PairMicrocontact::coeff(int narg, char** arg) {
  if (narg != 2 || std::string(arg[0]) != "*" || std::string(arg[1]) != "*")
    error->all(FLERR, "pair_coeff for microcontact: pair_coeff * * (the law is set by pair_style)");
  if (!allocated) {
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  }
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) setflag[i][j] = 1;
}

void PairMicrocontact::modify_params(int narg, char** arg) {
  if (narg == 2 && std::string(arg[0]) == "bond" && std::string(arg[1]) == "install") {
    if (!loop_->has_bond())
      error->all(FLERR, "pair_modify bond install: the law of pair_style microcontact (" + loop_->name() +
                            ") has no bonded part");
    install_bonds_ = true;
    return;
  }
  Pair::modify_params(narg, arg);
}

void PairMicrocontact::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair_style microcontact requires atom_style sphere");
  if (domain->dimension != loop_->dimension())
    error->all(FLERR, "pair_style microcontact: its law is of dimension " + std::to_string(loop_->dimension()) +
                          " (the dimension when pair_style was given), the simulation's " +
                          std::to_string(domain->dimension) + ": give pair_style after the dimension command");
  if (force->newton_pair) error->all(FLERR, "pair_style microcontact requires newton pair off");
  if (!comm->ghost_velocity) error->all(FLERR, "pair_style microcontact requires comm_modify vel yes");
  // The line-search minimizers descend the energy, which this style does not give (0): they take their largest step.
  if (update->whichflag == 2 && std::string(update->minimize_style).rfind("fire", 0) != 0 &&
      std::string(update->minimize_style) != "quickmin")
    error->all(FLERR, std::string("pair_style microcontact: min_style ") + update->minimize_style +
                          " needs a pair energy, which this style does not give (its line search would take the " +
                          "largest step, dmax): give min_style fire (or quickmin), which follow the forces");
  if (!atom->tag_enable)
    error->all(FLERR,
               "pair_style microcontact requires atom IDs (not atom_modify id no): the contact histories "
               "are keyed by them");
  if (std::string(update->unit_style) != "si")
    error->all(FLERR, std::string("pair_style microcontact requires units si (its parameters and defaults are SI "
                                  "magnitudes: N/m, N, m), not units ") +
                          update->unit_style);
  Pair* first = force->pair_match("microcontact", 1, 1);
  if (first && first != force->pair_match("microcontact", 1, 2))
    error->all(FLERR, std::string("pair_style hybrid: microcontact may be one sub-style only: two would keep their "
                                  "contact states in one history (fix ") +
                          history_id + "), each overwriting the other's; give one microcontact with the summed law");
  if (!rnb_variable_.empty()) {
    rnb_index_ = input->variable->find(rnb_variable_.c_str());
    if (rnb_index_ < 0 || !input->variable->equalstyle(rnb_index_))
      error->all(FLERR, "pair_style microcontact: " + rnb_variable_ + " is not an equal-style variable");
  }
  // As pair granular: without a cutoff a pair is listed while its gap r - r_i - r_j is below the skin (a size list),
  // not while r is below twice the largest radius plus the skin, which lists many more pairs of small disks.
  const int request = neighbor->request(this, instance_me);
  if (cutoff_ == 0.0) neighbor->requests[request]->size = 1;

  history();
  // The history fix hands the states to the atoms at pre_exchange: a fix before it that moves atoms between
  // processes there would move them without their states.
  for (int k = 0; k < modify->nfix && modify->fix[k] != history_; ++k) {
    const std::string style = modify->fix[k]->style;
    if (style == "balance" || style == "deform")
      error->all(FLERR, std::string("pair_style microcontact: fix ") + modify->fix[k]->id + " (" + style +
                            ") is defined before the pair style's history fix " + history_id + ": it would move " +
                            "atoms between processes before they carry their contact histories; define it after " +
                            "pair_style microcontact");
  }
  if (history_->law().empty()) history_->name_law(loop_->name());
  if (history_->words() != loop_->state_words() || history_->law() != loop_->name())
    error->all(FLERR, std::string("pair_style microcontact: fix ") + history_id + " holds the contact states of " +
                          "the law '" + history_->law() + "', not of '" + loop_->name() +
                          "': give the composition that made them, or unfix it and give pair_style again");
  if (history_->partners() < partners_)
    error->all(FLERR, std::string("pair_style microcontact: fix ") + history_id + " keeps at most " +
                          std::to_string(history_->partners()) + " partners an atom, fewer than partners " +
                          std::to_string(partners_) + ": to raise it, write_restart, then read_restart in a new " +
                          "input and give pair_style microcontact partners " + std::to_string(partners_));
  ledger_ = false;
  for (int k = 0; k < modify->ncompute; ++k)
    ledger_ = ledger_ || std::string(modify->compute[k]->style) == "microcontact";

  // As pair granular: the disks that fix pour and fix deposit will insert count among the largest (LAMMPS lets no
  // other fix that inserts or grows disks be asked: for fix adapt of the diameter give cutoff).
  double largest = 0.0;
  for (int k = 0; k < modify->nfix; ++k) {
    const std::string style = modify->fix[k]->style;
    if (style.rfind("pour", 0) != 0 && style.rfind("deposit", 0) != 0) continue;
    for (int type = 1; type <= atom->ntypes; ++type) {
      int asked = type;
      if (const void* r = modify->fix[k]->extract("radius", asked))
        largest = std::max(largest, *static_cast<const double*>(r));
    }
  }
  for (int i = 0; i < atom->nlocal; ++i) largest = std::max(largest, atom->radius[i]);
  MPI_Allreduce(&largest, &contact_reach_, 1, MPI_DOUBLE, MPI_MAX, world);
  contact_reach_ = std::max(2.0 * contact_reach_, cutoff_);
  if (contact_reach_ <= 0.0) error->all(FLERR, "pair_style microcontact: no disk and no cutoff");
  // A pair listed through two periodic images would get one history twice (it is keyed by the partner's ID).
  const double listed = contact_reach_ + neighbor->skin;
  for (int d = 0; d < domain->dimension; ++d)
    if (domain->periodicity[d] && domain->prd[d] < 2.0 * listed)
      error->all(FLERR, std::string("pair_style microcontact: the periodic box is ") + std::to_string(domain->prd[d]) +
                            " m wide in " + "xyz"[d] + ", narrower than twice the reach of a listed pair (2 x (" +
                            std::to_string(contact_reach_) + " + skin " + std::to_string(neighbor->skin) +
                            ") m): a pair would be seen through two images; widen the box");
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "pair_style microcontact: " + loop_->name() + ", cutoff " + std::to_string(contact_reach_) + " m\n");
}

double PairMicrocontact::init_one(int, int) { return contact_reach_; }

// neighbor multi with collection/interval sorts the atoms by these: a contact reaches r_i + r_j.
double PairMicrocontact::atom2cut(int i) { return 2.0 * atom->radius[i]; }
double PairMicrocontact::radii2cut(double r1, double r2) { return r1 + r2; }

double PairMicrocontact::memory_usage() {
  return Pair::memory_usage() + (allocated ? 2.0 * (atom->ntypes + 1) * (atom->ntypes + 1) * sizeof(double) : 0.0);
}

double PairMicrocontact::rnb() {
  if (rnb_variable_.empty()) return rnb_;
  const double value = input->variable->compute_equal(rnb_index_);
  if (eq12_) return (*eq12_)(value);
  try {
    microcontact::require(microcontact::parameters::rnb, value);  // as every host: refused, not clamped
  } catch (const std::invalid_argument& e) {
    error->all(FLERR, "pair_style microcontact: rnb v_" + rnb_variable_ + ": " + e.what());
  }
  return value;
}

microcontact::lammps::Frame PairMicrocontact::frame() {
  microcontact::lammps::Frame frame;
  frame.nlocal = atom->nlocal;
  frame.tag = atom->tag;
  frame.x = atom->x;
  frame.v = atom->v;
  frame.omega = atom->omega;
  frame.radius = atom->radius;
  frame.rmass = atom->rmass;
  frame.f = atom->f;
  frame.torque = atom->torque;
  frame.list = list;
  frame.history = history_;
  frame.account = &history_->account;
  frame.lammps_slip = lammps_slip_;
  frame.ledger = ledger_;
  return frame;
}

void PairMicrocontact::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) history_->bind(list, *loop_, ledger_);
  microcontact::lammps::Frame frame = this->frame();
  frame.step = {update->dt, rnb()};
  frame.install_bonds = install_bonds_;
  frame.setup = update->setupflag != 0;

  struct Virial final : microcontact::lammps::Tally {
    PairMicrocontact* owner;
    int nlocal;
    void pair(int a, int b, const double (&f)[3], const double (&d)[3]) override {
      owner->ev_tally_xyz(a, b, nlocal, 0, 0.0, 0.0, f[0], f[1], f[2], d[0], d[1], d[2]);
    }
  } virial;
  virial.owner = this;
  virial.nlocal = atom->nlocal;
  loop_->compute(frame, evflag ? &virial : nullptr);
  history_->changed();
  install_bonds_ = false;
}

// stored, slip, rolling, damping, bond (tension, shear, rolling), exchange, broken (tension, shear, rolling), bonds;
// in 3D then twisting, bond (twisting), broken (twisting)
void PairMicrocontact::account(double* out) {
  if (!list || !history_) error->all(FLERR, "compute microcontact: the pair style has not run yet");
  const microcontact::lammps::Census census = loop_->census(frame());
  const microcontact::lammps::Account& a = history_->account;
  const auto& l = a.ledger;
  using microcontact::spatial::Failure;
  const auto mode = [](Failure f) { return std::size_t(f); };
  const double mine[] = {census.stored,
                         l.slip,
                         l.rolling,
                         l.damping,
                         l.bond[mode(Failure::tension)],
                         l.bond[mode(Failure::shear)],
                         l.bond[mode(Failure::rolling)],
                         l.exchange,
                         a.broken[mode(Failure::tension)],
                         a.broken[mode(Failure::shear)],
                         a.broken[mode(Failure::rolling)],
                         census.bonds,
                         l.twisting,
                         l.bond[mode(Failure::twisting)],
                         a.broken[mode(Failure::twisting)]};
  static_assert(sizeof mine / sizeof(double) == account_size(3));
  MPI_Allreduce(mine, out, account_size(domain->dimension), MPI_DOUBLE, MPI_SUM, world);
}

}  // namespace LAMMPS_NS
