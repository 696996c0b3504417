#include "fix_microcontact_history.h"

#include <mpi.h>

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "neigh_list.h"

namespace LAMMPS_NS {

namespace {
constexpr double zero_bits = 0.0;
/// First word of the restart record: a record without it (an older version's) names no law.
constexpr double restart_magic = 4.2e9 + 2.0;
}  // namespace

FixMicrocontactHistory::FixMicrocontactHistory(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  const char* usage = "fix microcontact/history: fix ID group microcontact/history WORDS PARTNERS [law NAME]";
  if (narg != 5 && narg != 7) error->all(FLERR, usage);
  words_ = utils::inumeric(FLERR, arg[3], false, lmp);
  partners_ = utils::inumeric(FLERR, arg[4], false, lmp);
  if (words_ < 1 || partners_ < 1) error->all(FLERR, std::string(usage) + ": WORDS and PARTNERS must be at least 1");
  if (narg == 7) {
    if (std::string(arg[5]) != "law") error->all(FLERR, usage);
    law_ = arg[6];
    std::replace(law_.begin(), law_.end(), ',', ' ');
  }
  wd_header = 1;
  wd_section = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  stores_ids = 1;
  maxexchange = 2 + partners_ * (1 + words_);
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  std::fill(count_.begin(), count_.end(), 0);
  for (int i = 0; i < atom->nlocal; ++i) self_[std::size_t(i)] = atom->tag[i];
}

FixMicrocontactHistory::~FixMicrocontactHistory() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
}

int FixMicrocontactHistory::setmask() {
  return FixConst::PRE_EXCHANGE | FixConst::MIN_PRE_EXCHANGE | FixConst::POST_RUN;
}

void FixMicrocontactHistory::bind(NeighList* list, const microcontact::lammps::StateLaw& law, bool ledger) {
  const tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  // The states are keyed by the partners' IDs: after a renumbering they get their partners' new IDs.
  int mine[2] = {0, 0}, all[2];
  for (int i = 0; i < nlocal; ++i) {
    const std::size_t k = std::size_t(i);
    if (self_[k] != 0 && self_[k] != tag[i]) mine[0] = 1;
    if (count_[k] > 0) mine[1] = 1;
  }
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, world);
  if (all[0] && all[1]) renumber(law);
  for (int i = 0; i < nlocal; ++i) self_[std::size_t(i)] = tag[i];

  const std::size_t w = std::size_t(words_);
  std::size_t pairs = 0;
  for (int ii = 0; ii < list->inum; ++ii) pairs += std::size_t(list->numneigh[list->ilist[ii]]);
  pairs_.assign(pairs * w, 0.0);
  std::vector<char> found(base(nlocal), 0);  // per carried state: its pair is in the list
  // The slot of atom i's state for `other`, counted from its first; partners_ when it carries none.
  const auto slot = [&](int i, tagint other) {
    const tagint* first = partner_.data() + base(i);
    const tagint* last = first + count_[std::size_t(i)];
    const tagint* m = std::find(first, last, other);
    return m == last ? std::size_t(partners_) : std::size_t(m - first);
  };
  double* s = pairs_.data();
  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; ++jj, s += w) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      std::size_t m = slot(i, tag[j]);
      if (m < std::size_t(partners_)) {
        std::copy_n(&state_[(base(i) + m) * w], w, s);
        found[base(i) + m] = 1;
      }
      if (j < nlocal && tag[j] < tag[i] && (m = slot(j, tag[i])) < std::size_t(partners_)) found[base(j) + m] = 1;
    }
  }
  // A bonded pair that left the list (its gap grew past the skin) breaks in tension, booked by its atom of lower ID;
  // a partner that no longer exists was deleted, and its bonds go with it.
  std::vector<std::size_t> gone;  // slots of the bonded states whose pair has left the list
  for (int i = 0; i < nlocal; ++i)
    for (std::size_t m = base(i), end = m + std::size_t(count_[std::size_t(i)]); m < end; ++m)
      if (!found[m] && tag[i] < partner_[m] && law.bonded(&state_[m * w])) gone.push_back(m);
  const std::vector<char> exists = partners_exist(gone);
  const std::size_t tension = std::size_t(microcontact::Failure::tension);
  for (std::size_t k = 0; k < gone.size(); ++k) {
    if (!exists[k]) continue;
    account.broken[tension] += 1.0;
    if (ledger) account.ledger.bond[tension] += law.stored_energy(&state_[gone[k] * w]);
  }
  bound_tag_.assign(tag, tag + nlocal + atom->nghost);
  list_ = list;
  nlocal_ = nlocal;
  unsynced_ = true;  // the atoms still carry the pairs that have left the list
}

// Whether the partners of the given slots are atoms of some process: collective, and only when some process asks.
std::vector<char> FixMicrocontactHistory::partners_exist(const std::vector<std::size_t>& slots) {
  int count = int(slots.size()), total = 0;
  MPI_Allreduce(&count, &total, 1, MPI_INT, MPI_SUM, world);
  if (total == 0) return {};
  std::vector<int> counts(std::size_t(comm->nprocs)), offsets(std::size_t(comm->nprocs), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (std::size_t p = 1; p < counts.size(); ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<tagint> mine(slots.size()), asked(static_cast<std::size_t>(total));
  for (std::size_t k = 0; k < slots.size(); ++k) mine[k] = partner_[slots[k]];
  MPI_Allgatherv(mine.data(), count, MPI_LMP_TAGINT, asked.data(), counts.data(), offsets.data(), MPI_LMP_TAGINT,
                 world);
  std::unordered_map<tagint, int> owned;
  for (int i = 0; i < atom->nlocal; ++i) owned.emplace(atom->tag[i], i);
  std::vector<int> here(asked.size()), anywhere(asked.size());
  for (std::size_t k = 0; k < asked.size(); ++k) here[k] = owned.count(asked[k]) ? 1 : 0;
  MPI_Allreduce(here.data(), anywhere.data(), total, MPI_INT, MPI_MAX, world);
  std::vector<char> exists(slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k)
    exists[k] = char(anywhere[std::size_t(offsets[std::size_t(comm->me)]) + k]);
  return exists;
}

// delete_atoms compress yes (its default) or reset_atom_ids gave the atoms new IDs: every process learns each atom's
// old and new ID, and each carried state gets its partner's new ID, mirrored where the pair's atom of lower ID has
// become the other one; a state whose partner has gone is dropped.
void FixMicrocontactHistory::renumber(const microcontact::lammps::StateLaw& law) {
  const tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<tagint> mine;
  mine.reserve(2 * std::size_t(nlocal));
  for (int i = 0; i < nlocal; ++i) {
    if (self_[std::size_t(i)] == 0) continue;  // new since the states were kept: no one's partner
    mine.push_back(self_[std::size_t(i)]);
    mine.push_back(tag[i]);
  }
  int count = int(mine.size());
  std::vector<int> counts(std::size_t(comm->nprocs)), offsets(std::size_t(comm->nprocs), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (std::size_t p = 1; p < counts.size(); ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<tagint> pairs(std::size_t(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_LMP_TAGINT, pairs.data(), counts.data(), offsets.data(), MPI_LMP_TAGINT,
                 world);
  std::unordered_map<tagint, tagint> renamed;
  renamed.reserve(pairs.size() / 2);
  for (std::size_t k = 0; k < pairs.size(); k += 2) renamed.emplace(pairs[k], pairs[k + 1]);
  const std::size_t w = std::size_t(words_);
  for (int i = 0; i < nlocal; ++i) {
    const tagint was = self_[std::size_t(i)];
    int kept = 0;
    for (std::size_t m = base(i), end = m + std::size_t(count_[std::size_t(i)]); m < end; ++m) {
      const auto found = renamed.find(partner_[m]);
      if (found == renamed.end()) continue;  // the partner was deleted
      const std::size_t to = base(i) + std::size_t(kept++);
      if ((was < partner_[m]) != (tag[i] < found->second)) law.mirror(&state_[m * w]);
      partner_[to] = found->second;
      if (to != m) std::copy_n(&state_[m * w], w, &state_[to * w]);
    }
    count_[std::size_t(i)] = kept;
  }
}

void FixMicrocontactHistory::sync() {
  if (!unsynced_ || !list_) return;
  const NeighList& list = *list_;
  const int nlocal = atom->nlocal;
  const tagint* tag = atom->tag;
  const std::size_t w = std::size_t(words_);
  // Where the atoms of the build are now: where they were, unless a fix before this one at this step has added,
  // deleted or moved atoms (fix evaporate, deposit, pour).
  bool same = nlocal == nlocal_;
  for (int k = 0; same && k < nlocal; ++k) same = tag[k] == bound_tag_[std::size_t(k)];
  std::unordered_map<tagint, int> now;
  if (!same)
    for (int k = 0; k < nlocal; ++k) now.emplace(tag[k], k);
  const auto where = [&](int k) {
    if (same) return k;
    const auto found = now.find(bound_tag_[std::size_t(k)]);
    return found == now.end() ? -1 : found->second;
  };
  const auto keep = [&](int owner, tagint other, const double* s) {
    if (owner < 0) return;  // deleted since the build
    const int k = count_[std::size_t(owner)]++;
    if (k >= partners_)
      error->one(FLERR, "fix microcontact/history: an atom has more than " + std::to_string(partners_) +
                            " partners with a contact history: give pair_style microcontact a larger partners");
    const std::size_t slot = base(owner) + std::size_t(k);
    partner_[slot] = other;
    std::copy_n(s, w, &state_[slot * w]);
  };
  // A state of zero bits is a new pair's: bind gives it back without being told.
  const auto zero = [w](const double* s) {
    return std::all_of(s, s + w, [](double v) { return std::memcmp(&v, &zero_bits, sizeof v) == 0; });
  };
  std::fill_n(count_.begin(), nlocal, 0);
  const double* s = pairs_.data();
  for (int ii = 0; ii < list.inum; ++ii) {
    const int i = list.ilist[ii];
    for (int jj = 0; jj < list.numneigh[i]; ++jj, s += w) {
      if (zero(s)) continue;
      const int j = list.firstneigh[i][jj] & NEIGHMASK;
      keep(where(i), bound_tag_[std::size_t(j)], s);
      if (j < nlocal_) keep(where(j), bound_tag_[std::size_t(i)], s);
    }
  }
  unsynced_ = false;
}

void FixMicrocontactHistory::grow_arrays(int nmax) {
  count_.resize(std::size_t(nmax), 0);
  self_.resize(std::size_t(nmax), 0);
  partner_.resize(base(nmax), 0);
  state_.resize(base(nmax) * std::size_t(words_), 0.0);
}

void FixMicrocontactHistory::copy_arrays(int i, int j, int /*delflag*/) {
  const std::size_t w = std::size_t(words_);
  count_[std::size_t(j)] = count_[std::size_t(i)];
  self_[std::size_t(j)] = self_[std::size_t(i)];
  std::copy_n(&partner_[base(i)], partners_, &partner_[base(j)]);
  std::copy_n(&state_[base(i) * w], std::size_t(partners_) * w, &state_[base(j) * w]);
}

void FixMicrocontactHistory::set_arrays(int i) {
  count_[std::size_t(i)] = 0;
  self_[std::size_t(i)] = 0;
  const auto kept = read_.find(atom->tag[i]);  // the states read_data read for it
  if (kept == read_.end()) return;
  const std::size_t w = std::size_t(words_);
  const std::vector<double>& states = kept->second;
  for (std::size_t k = 0; k < states.size(); k += 1 + w) {
    const std::size_t slot = base(i) + std::size_t(count_[std::size_t(i)]++);
    partner_[slot] = tagint(ubuf(states[k]).i);
    std::copy_n(&states[k + 1], w, &state_[slot * w]);
  }
  self_[std::size_t(i)] = atom->tag[i];
  read_.erase(kept);
}

int FixMicrocontactHistory::pack(int i, double* buf) const {
  const std::size_t w = std::size_t(words_);
  int n = 0;
  buf[n++] = count_[std::size_t(i)];
  buf[n++] = ubuf(self_[std::size_t(i)]).d;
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
  const int count = int(buf[n++]);
  if (count > partners_)
    error->one(FLERR, "fix microcontact/history: an atom carries " + std::to_string(count) +
                          " contact histories, more than partners " + std::to_string(partners_) +
                          ": give pair_style microcontact partners " + std::to_string(count) + " or more");
  count_[std::size_t(i)] = count;
  self_[std::size_t(i)] = tagint(ubuf(buf[n++]).i);
  for (std::size_t m = base(i), end = m + std::size_t(count); m < end; ++m) {
    partner_[m] = tagint(ubuf(buf[n++]).i);
    std::copy_n(buf + n, w, &state_[m * w]);
    n += words_;
  }
  return n;
}

namespace {
const char* const data_section = "MicrocontactHistories";
const char* const data_header = "microcontact histories";
}  // namespace

// write_data calls init() on every process before it writes the header (with noinit it does not, and
// write_data_section_size finds the count changed): the states carried now, those of the end of the last run.
void FixMicrocontactHistory::init() {
  bigint mine = 0;
  for (int i = 0; i < atom->nlocal; ++i) mine += count_[std::size_t(i)];
  MPI_Allreduce(&mine, &data_rows_, 1, MPI_LMP_BIGINT, MPI_SUM, world);
}

void FixMicrocontactHistory::write_data_header(FILE* fp, int) {
  if (data_rows_ > 0) std::fprintf(fp, BIGINT_FORMAT " %s\n", data_rows_, data_header);
}

// A row a carried state: the atom's ID, its partner's, the state's words as their 64 bits (exact, NaN payloads too).
void FixMicrocontactHistory::write_data_section_size(int, int& rows, int& columns) {
  sync();
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; ++i) mine += count_[std::size_t(i)];
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all != data_rows_)
    error->all(FLERR, "write_data: fix microcontact/history counted its states at init: do not give write_data noinit");
  rows = int(mine);
  columns = 2 + words_;
}

void FixMicrocontactHistory::write_data_section_pack(int, double** buf) {
  const std::size_t w = std::size_t(words_);
  double** row = buf;
  for (int i = 0; i < atom->nlocal; ++i)
    for (std::size_t m = base(i), end = m + std::size_t(count_[std::size_t(i)]); m < end; ++m, ++row) {
      (*row)[0] = ubuf(atom->tag[i]).d;
      (*row)[1] = ubuf(partner_[m]).d;
      std::copy_n(&state_[m * w], w, *row + 2);
    }
}

void FixMicrocontactHistory::write_data_section_keyword(int, FILE* fp) {
  if (data_rows_ > 0) std::fprintf(fp, "\n%s\n\n", data_section);
}

void FixMicrocontactHistory::write_data_section(int, FILE* fp, int rows, double** buf, int) {
  for (int r = 0; r < rows; ++r) {
    std::fprintf(fp, TAGINT_FORMAT " " TAGINT_FORMAT, tagint(ubuf(buf[r][0]).i), tagint(ubuf(buf[r][1]).i));
    for (int k = 0; k < words_; ++k) {
      std::int64_t bits;
      std::memcpy(&bits, &buf[r][2 + k], sizeof bits);
      std::fprintf(fp, " %" PRId64, bits);
    }
    std::fputc('\n', fp);
  }
}

void FixMicrocontactHistory::read_data_header(char* line) {
  if (std::sscanf(line, BIGINT_FORMAT, &data_rows_) != 1 || data_rows_ < 0)
    error->all(FLERR, std::string("read_data: no count in the header line '") + line + "'");
}

bigint FixMicrocontactHistory::read_data_skip_lines(char*) { return data_rows_; }

// The rows of write_data_section: each atom owned here takes its states (IDs shifted by id_offset).
void FixMicrocontactHistory::read_data_section(char* keyword, int lines, char* buf, tagint id_offset) {
  const bool mapped = atom->map_style != Atom::MAP_NONE;
  if (!mapped) {
    atom->map_init();
    atom->map_set();
  }
  const std::size_t w = std::size_t(words_);
  std::vector<std::int64_t> values(2 + w);
  for (int l = 0; l < lines; ++l) {
    char* next = std::strchr(buf, '\n');
    *next = '\0';
    std::size_t n = 0;
    for (char *p = buf, *end = nullptr; n <= values.size(); p = end, ++n) {
      const long long v = std::strtoll(p, &end, 10);
      if (end == p) break;
      if (n < values.size()) values[n] = v;
    }
    if (n != values.size())
      error->all(FLERR, std::string("read_data: the line '") + buf + "' of the " + keyword + " section: an atom ID, " +
                            "its partner's and the " + std::to_string(words_) + " words of a state of the law '" +
                            law_ + "' were expected");
    // Kept until read_data initialises the new atoms' per-atom values (set_arrays), which would clear them.
    const int i = atom->map(tagint(values[0]) + id_offset);
    if (i >= 0 && i < atom->nlocal) {
      std::vector<double>& kept = read_[atom->tag[i]];
      if (kept.size() >= std::size_t(partners_) * (1 + w))
        error->one(FLERR, std::string("read_data: an atom of the ") + keyword + " section carries more than partners " +
                              std::to_string(partners_) + " contact histories: give pair_style microcontact a " +
                              "larger partners");
      kept.push_back(ubuf(tagint(values[1]) + id_offset).d);
      const std::size_t at = kept.size();
      kept.resize(at + w);
      std::memcpy(&kept[at], &values[2], w * sizeof(double));
    }
    buf = next + 1;
  }
  if (!mapped) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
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

// The record: the magic word, the state's words, the length of the law's name, the account of all processes (its
// size that of the dimension), the name. Read back, process 0 carries the account.
void FixMicrocontactHistory::write_restart(FILE* fp) {
  using microcontact::lammps::Account;
  const auto mine = account.values(domain->dimension);
  const std::size_t size = Account::size(domain->dimension);
  std::vector<double> record(4 + size + (law_.size() + sizeof(double) - 1) / sizeof(double), 0.0);
  record[0] = restart_magic;
  record[1] = words_;
  record[2] = double(law_.size());
  MPI_Allreduce(mine.data(), &record[4], int(size), MPI_DOUBLE, MPI_SUM, world);
  std::memcpy(&record[4 + size], law_.data(), law_.size());
  if (comm->me == 0) {
    const int bytes = int(record.size() * sizeof(double));
    std::fwrite(&bytes, sizeof bytes, 1, fp);
    std::fwrite(record.data(), sizeof(double), record.size(), fp);
  }
}

void FixMicrocontactHistory::restart(char* buf) {
  using microcontact::lammps::Account;
  double head[4];
  std::memcpy(head, buf, sizeof head);
  if (head[0] != restart_magic)
    error->all(FLERR,
               "fix microcontact/history: the restart file's contact histories name no law (written by an earlier "
               "version): they cannot be checked against this pair style; write the restart file again");
  const int words = int(head[1]);
  const std::size_t size = Account::size(domain->dimension);
  const std::string law(buf + (4 + size) * sizeof(double), std::size_t(head[2]));
  if (words != words_ || (!law_.empty() && law != law_))
    error->all(FLERR, "pair_style microcontact: the restart file holds the contact histories of the law '" + law +
                          "' (" + std::to_string(words) + " words a state), not of this pair style's '" + law_ + "' (" +
                          std::to_string(words_) + "): give pair_style microcontact the composition of " +
                          "the restart file");
  law_ = law;
  std::vector<double> values(size);
  std::memcpy(values.data(), buf + 4 * sizeof(double), size * sizeof(double));
  account = comm->me == 0 ? Account::from(values.data(), domain->dimension) : Account{};
}

int FixMicrocontactHistory::size_restart(int i) {
  sync();  // a restart file written during a run: the states of this step's forces
  return 3 + count_[std::size_t(i)] * (1 + words_);
}
int FixMicrocontactHistory::maxsize_restart() { return 3 + partners_ * (1 + words_); }

double FixMicrocontactHistory::memory_usage() {
  return double(count_.capacity() * sizeof(int) + (self_.capacity() + partner_.capacity()) * sizeof(tagint) +
                (state_.capacity() + pairs_.capacity()) * sizeof(double) + bound_tag_.capacity() * sizeof(tagint));
}

}  // namespace LAMMPS_NS
