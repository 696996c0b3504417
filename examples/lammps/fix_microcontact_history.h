/// @brief fix microcontact/history: each atom carries the contact states of its neighbour pairs, keyed by the
/// partner's atom ID, so that a state moves with the atom between processes and goes into restart files
/// (docs/lammps.md). pair_style microcontact creates it; between neighbour-list builds it keeps, parallel to the
/// list, where each pair's state sits in the arrays of its two atoms. It also keeps the pair's Account, summed
/// over processes into restart files.
#pragma once

#include <cstddef>
#include <cstdio>
#include <vector>

#include "account.h"
#include "fix.h"
#include "lmptype.h"

namespace LAMMPS_NS {

class FixMicrocontactHistory : public Fix {
 public:
  /// fix ID group microcontact/history WORDS PARTNERS: a state of WORDS doubles, at most PARTNERS per atom.
  FixMicrocontactHistory(LAMMPS* lmp, int narg, char** arg);
  ~FixMicrocontactHistory() override;
  int setmask() override { return 0; }

  /// After a neighbour-list build: every pair of `list` gets the state its atoms carried for each other
  /// (zero for a new pair); the atoms drop the states of partners no longer in the list.
  void bind(class NeighList* list);
  /// The state of the jj-th pair of the ii-th atom of the bound list, and, when its second atom is owned here,
  /// the copy that atom carries (nullptr for a ghost: its owner keeps that copy).
  double* state(std::size_t pair) noexcept { return &state_[slot_i_[pair]]; }
  double* mirror(std::size_t pair) noexcept {
    return slot_j_[pair] < 0 ? nullptr : &state_[std::size_t(slot_j_[pair])];
  }
  std::size_t first_pair(int ii) const noexcept { return first_[std::size_t(ii)]; }
  int words() const noexcept { return words_; }
  microcontact::lammps::Account account;  ///< this process's share

  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  void set_arrays(int i) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int i) override;
  int maxsize_restart() override;

 private:
  int pack(int i, double* buf) const;
  int unpack(int i, const double* buf);
  std::size_t base(int i) const noexcept { return std::size_t(i) * std::size_t(partners_); }

  int words_;                        ///< doubles per state
  int partners_;                     ///< most partners one atom may carry
  std::vector<int> count_;           ///< per atom: partners carried
  std::vector<tagint> partner_;      ///< per atom, per partner: its ID
  std::vector<double> state_;        ///< per atom, per partner: the state
  std::vector<std::size_t> first_;   ///< per list atom: index of its first pair
  std::vector<std::size_t> slot_i_;  ///< per pair: offset of the state in state_, in the list's atom i
  std::vector<long> slot_j_;         ///< per pair: offset of the copy in atom j, or -1 for a ghost j
};

}  // namespace LAMMPS_NS
