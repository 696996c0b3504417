#include "fix_microcontact_history.h"

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "neigh_list.h"

namespace LAMMPS_NS {

namespace {
constexpr double zero_bits = 0.0;
}

FixMicrocontactHistory::FixMicrocontactHistory(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 5) error->all(FLERR, "Illegal fix microcontact/history command");
  words_ = std::stoi(arg[3]);
  partners_ = std::stoi(arg[4]);
  if (words_ < 1 || partners_ < 1) error->all(FLERR, "Illegal fix microcontact/history command");
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  stores_ids = 1;
  maxexchange = 1 + partners_ * (1 + words_);
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  std::fill(count_.begin(), count_.end(), 0);
}

FixMicrocontactHistory::~FixMicrocontactHistory() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
}

int FixMicrocontactHistory::setmask() {
  return FixConst::PRE_EXCHANGE | FixConst::MIN_PRE_EXCHANGE | FixConst::POST_RUN;
}

void FixMicrocontactHistory::bind(NeighList* list) {
  const tagint* tag = atom->tag;
  const std::size_t w = std::size_t(words_);
  std::size_t pairs = 0;
  for (int ii = 0; ii < list->inum; ++ii) pairs += std::size_t(list->numneigh[list->ilist[ii]]);
  pairs_.assign(pairs * w, 0.0);
  double* s = pairs_.data();
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const std::size_t first = base(i), last = first + std::size_t(count_[std::size_t(i)]);
    for (int jj = 0; jj < list->numneigh[i]; ++jj, s += w) {
      const tagint other = tag[list->firstneigh[i][jj] & NEIGHMASK];
      const tagint* carried = partner_.data();
      const std::size_t m = std::size_t(std::find(carried + first, carried + last, other) - carried);
      if (m < last) std::copy_n(&state_[m * w], w, s);
    }
  }
  list_ = list;
  nlocal_ = atom->nlocal;
  unsynced_ = true;  // the atoms still carry the pairs that have left the list
}

void FixMicrocontactHistory::sync() {
  if (!unsynced_ || !list_) return;
  const NeighList& list = *list_;
  const tagint* tag = atom->tag;
  const std::size_t w = std::size_t(words_);
  const auto keep = [&](int owner, tagint other, const double* s) {
    const int k = count_[std::size_t(owner)]++;
    if (k >= partners_) error->one(FLERR, "fix microcontact/history: an atom has more partners than allowed");
    const std::size_t slot = base(owner) + std::size_t(k);
    partner_[slot] = other;
    std::copy_n(s, w, &state_[slot * w]);
  };
  // A state of zero bits is a new pair's: bind gives it back without being told.
  const auto zero = [w](const double* s) {
    return std::all_of(s, s + w, [](double v) { return std::memcmp(&v, &zero_bits, sizeof v) == 0; });
  };
  std::fill_n(count_.begin(), nlocal_, 0);
  const double* s = pairs_.data();
  for (int ii = 0; ii < list.inum; ++ii) {
    const int i = list.ilist[ii];
    for (int jj = 0; jj < list.numneigh[i]; ++jj, s += w) {
      if (zero(s)) continue;
      const int j = list.firstneigh[i][jj] & NEIGHMASK;
      keep(i, tag[j], s);
      if (j < nlocal_) keep(j, tag[i], s);
    }
  }
  unsynced_ = false;
}

void FixMicrocontactHistory::grow_arrays(int nmax) {
  count_.resize(std::size_t(nmax), 0);
  partner_.resize(base(nmax), 0);
  state_.resize(base(nmax) * std::size_t(words_), 0.0);
}

void FixMicrocontactHistory::copy_arrays(int i, int j, int /*delflag*/) {
  const std::size_t w = std::size_t(words_);
  count_[std::size_t(j)] = count_[std::size_t(i)];
  std::copy_n(&partner_[base(i)], partners_, &partner_[base(j)]);
  std::copy_n(&state_[base(i) * w], std::size_t(partners_) * w, &state_[base(j) * w]);
}

void FixMicrocontactHistory::set_arrays(int i) { count_[std::size_t(i)] = 0; }

int FixMicrocontactHistory::pack(int i, double* buf) const {
  const std::size_t w = std::size_t(words_);
  int n = 0;
  buf[n++] = count_[std::size_t(i)];
  for (std::size_t m = base(i), end = m + std::size_t(count_[std::size_t(i)]); m < end; ++m) {
    buf[n++] = ubuf(partner_[m]).d;
    std::copy_n(&state_[m * w], w, buf + n);
    n += words_;
  }
  return n;
}

int FixMicrocontactHistory::unpack(int i, const double* buf) {
  const std::size_t w = std::size_t(words_);
  int n = 0;
  count_[std::size_t(i)] = int(buf[n++]);
  for (std::size_t m = base(i), end = m + std::size_t(count_[std::size_t(i)]); m < end; ++m) {
    partner_[m] = tagint(ubuf(buf[n++]).i);
    std::copy_n(buf + n, w, &state_[m * w]);
    n += words_;
  }
  return n;
}

int FixMicrocontactHistory::pack_exchange(int i, double* buf) { return pack(i, buf); }
int FixMicrocontactHistory::unpack_exchange(int nlocal, double* buf) { return unpack(nlocal, buf); }

// A restart record starts with its own length.
int FixMicrocontactHistory::pack_restart(int i, double* buf) {
  sync();
  const int n = pack(i, buf + 1) + 1;
  buf[0] = n;
  return n;
}

void FixMicrocontactHistory::unpack_restart(int nlocal, int nth) {
  const double* record = atom->extra[nlocal];
  for (int k = 0; k < nth; ++k) record += int(record[0]);
  unpack(nlocal, record + 1);
}

// The account of all processes goes into the file; read back, process 0 carries it.
void FixMicrocontactHistory::write_restart(FILE* fp) {
  using microcontact::lammps::Account;
  const auto mine = account.values();
  double all[Account::size];
  MPI_Allreduce(mine.data(), all, int(Account::size), MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const int bytes = int(sizeof all);
    std::fwrite(&bytes, sizeof bytes, 1, fp);
    std::fwrite(all, sizeof all, 1, fp);
  }
}

void FixMicrocontactHistory::restart(char* buf) {
  account = comm->me == 0 ? microcontact::lammps::Account::from(reinterpret_cast<const double*>(buf))
                          : microcontact::lammps::Account{};
}

int FixMicrocontactHistory::size_restart(int i) {
  sync();  // a restart file written during a run: the states of this step's forces
  return 2 + count_[std::size_t(i)] * (1 + words_);
}
int FixMicrocontactHistory::maxsize_restart() { return 2 + partners_ * (1 + words_); }

}  // namespace LAMMPS_NS
