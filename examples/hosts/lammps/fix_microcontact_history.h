/// @brief fix microcontact/history: the contact states of pair_style microcontact (docs/lammps.md). Between
/// neighbour-list builds the states sit in one array parallel to the list, a pair after the other; before atoms
/// move between processes, at the end of a run and for restart files each atom gets the states of its pairs, keyed
/// by the partner's atom ID, so that a state moves with the atom; after a build they go back into the array. It
/// also keeps the pair's Account, summed over processes into restart files, and the name of the law whose states
/// it holds, so that a pair style of another composition (after read_restart too) is refused.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "account.h"
#include "fix.h"
#include "lmptype.h"

namespace LAMMPS_NS {

class FixMicrocontactHistory : public Fix {
 public:
  /// fix ID group microcontact/history WORDS PARTNERS [law NAME]: a state of WORDS doubles, at most PARTNERS per
  /// atom; NAME the law's name with commas for spaces.
  FixMicrocontactHistory(LAMMPS* lmp, int narg, char** arg);
  ~FixMicrocontactHistory() override;
  int setmask() override;

  /// After a neighbour-list build: every pair of `list` gets the state its first atom carried for the second
  /// (zero for a new pair). A carried state whose pair is no longer in the list and that `law` says is bonded is
  /// a bond broken in tension: counted, with its stored energy booked as released when `ledger` (by the atom of
  /// lower ID), unless its partner was deleted. Atom IDs changed since the states were kept (delete_atoms compress yes)
  /// are followed.
  void bind(class NeighList* list, const microcontact::lammps::StateLaw& law, bool ledger);
  /// The states of the bound list, pair after pair in list order, words() doubles each. The pair style marks
  /// them changed() when it writes them.
  double* states() noexcept { return pairs_.data(); }
  void changed() noexcept { unsynced_ = true; }
  /// The pair style and its list are going: the atoms keep what they got at the end of the last run.
  void unbind() noexcept { list_ = nullptr; }
  int words() const noexcept { return words_; }
  int partners() const noexcept { return partners_; }
  /// The law of the states (its name with spaces), empty until a pair style names it.
  const std::string& law() const noexcept { return law_; }
  void name_law(const std::string& name) { law_ = name; }
  microcontact::lammps::Account account;  ///< this process's share

  void pre_exchange() override { sync(); }
  void min_pre_exchange() override { sync(); }
  void post_run() override { sync(); }
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;
  double memory_usage() override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  void set_arrays(int i) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  /// write_data and read_data: the header line "N microcontact histories" and the section MicrocontactHistories,
  /// a line a carried state: the atom's ID, its partner's, the state's words as 64-bit integers (their bits); written
  /// only when some atom carries a state (docs/lammps/fix_microcontact_history.md).
  void init() override;
  void write_data_header(FILE* fp, int) override;
  void write_data_section_size(int, int& rows, int& columns) override;
  void write_data_section_pack(int, double** buf) override;
  void write_data_section_keyword(int, FILE* fp) override;
  void write_data_section(int, FILE* fp, int rows, double** buf, int) override;
  void read_data_header(char* line) override;
  void read_data_section(char* keyword, int lines, char* buf, tagint id_offset) override;
  bigint read_data_skip_lines(char*) override;

  int pack_restart(int i, double* buf) override;
  void unpack_restart(int nlocal, int nth) override;
  int size_restart(int i) override;
  int maxsize_restart() override;

 private:
  /// Each owned atom of the bound list gets the non-zero states of its pairs (both atoms of a pair owned
  /// here get a copy), when the array has changed since. The atoms are found by the IDs they had at the build,
  /// so a fix that added, deleted or moved atoms before this one at the same step changes nothing.
  void sync();
  void renumber(const microcontact::lammps::StateLaw& law);
  std::vector<char> partners_exist(const std::vector<std::size_t>& slots);
  int pack(int i, double* buf) const;
  int unpack(int i, const double* buf);
  std::size_t base(int i) const noexcept { return std::size_t(i) * std::size_t(partners_); }

  int words_;                        ///< doubles per state
  int partners_;                     ///< most partners one atom may carry
  std::string law_;                  ///< the law of the states
  std::vector<int> count_;           ///< per atom: partners carried
  std::vector<tagint> self_;         ///< per atom: its ID when the states were last bound (0: new atom)
  std::vector<tagint> partner_;      ///< per atom, per partner: its ID
  std::vector<double> state_;        ///< per atom, per partner: the state
  std::vector<double> pairs_;        ///< per pair of the bound list: the state
  std::vector<tagint> bound_tag_;    ///< per owned and ghost atom: its ID at the build
  class NeighList* list_ = nullptr;  ///< the bound list
  int nlocal_ = 0;                   ///< owned atoms when it was bound
  bool unsynced_ = false;            ///< pairs_ has changed since the atoms got their states
  std::unordered_map<tagint, std::vector<double>> read_;  ///< read_data: per atom ID, its partners' IDs and states
  bigint data_rows_ = 0;  ///< the states carried at init (write_data), or of the data file's header
};

}  // namespace LAMMPS_NS
