/// @brief Contacts keyed by (i, j) that keep their law state between steps and across rebuilds (docs/integrator.md).
#pragma once

#include <cstdint>
#include <vector>

#include "dem2d/cell_list.hpp"

namespace dem2d {

/// One contact: bodies i and j (for a wall contact, j is the wall's index) and the law's state.
template <class State>
struct Contact {
  std::uint32_t i = 0, j = 0;
  State state{};
};

/// A vector of contacts sorted by (i, j). A rebuild merges the new candidates into it: a pair
/// already there keeps its state, a new one starts from State{}, and an old pair that is no
/// longer a candidate is dropped unless `keep(state)` says otherwise (a bond in tension).
template <class State>
class ContactList {
 public:
  std::vector<Contact<State>>& contacts() noexcept { return contacts_; }
  const std::vector<Contact<State>>& contacts() const noexcept { return contacts_; }
  std::size_t size() const noexcept { return contacts_.size(); }

  template <class Keep>
  void merge(const std::vector<Pair>& candidates, Keep keep) {
    next_.clear();
    auto old = contacts_.begin();
    const auto end = contacts_.end();
    auto before = [](std::uint32_t ai, std::uint32_t aj, std::uint32_t bi, std::uint32_t bj) {
      return ai < bi || (ai == bi && aj < bj);
    };
    for (const Pair& c : candidates) {
      for (; old != end && before(old->i, old->j, c.i, c.j); ++old)
        if (keep(old->state)) next_.push_back(*old);
      if (old != end && old->i == c.i && old->j == c.j) {
        next_.push_back(*old++);
      } else {
        next_.push_back({c.i, c.j, State{}});
      }
    }
    for (; old != end; ++old)
      if (keep(old->state)) next_.push_back(*old);
    contacts_.swap(next_);
  }

  /// Renumbers bodies after some were removed (`index[k]` < 0: gone); order is kept.
  void renumber(const std::vector<long>& index_i, const std::vector<long>& index_j) {
    std::size_t n = 0;
    for (auto& c : contacts_) {
      const long i = index_i[c.i], j = index_j[c.j];
      if (i < 0 || j < 0) continue;
      contacts_[n++] = {std::uint32_t(i), std::uint32_t(j), c.state};
    }
    contacts_.resize(n);
  }

 private:
  std::vector<Contact<State>> contacts_, next_;
};

}  // namespace dem2d
