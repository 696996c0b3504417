/// @brief Many contacts in one call: update() over a batch, the bonded contacts first so that the
/// law's bond branch is predictable (docs/performance.md, "The batched entry point").
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "microcontact/increment.hpp"

namespace microcontact {

/// Calls visit(k) once for every k in 0..n-1, chunk by chunk of `chunk` indices in order: within a
/// chunk those with bonded(k) first, then the others, each group in index order. Each group's visits
/// thus keep the order of the indices across the whole range. The split is branch-free, and a chunk
/// is small enough for what bonded(k) reads to be in L1 when visit(k) reads it again.
template <class Bonded, class Visit>
void visit_bonded_first(std::size_t n, Bonded bonded, Visit visit) {
  constexpr std::size_t chunk = 256;
  std::uint32_t first[chunk], rest[chunk];
  for (std::size_t begin = 0; begin < n; begin += chunk) {
    const std::size_t end = std::min(n, begin + chunk);
    std::size_t a = 0, b = 0;
    for (std::size_t k = begin; k < end; ++k) {
      const bool bond = bonded(k);
      first[a] = rest[b] = std::uint32_t(k);
      a += bond;
      b += !bond;
    }
    for (std::size_t q = 0; q < a; ++q) visit(first[q]);
    for (std::size_t q = 0; q < b; ++q) visit(rest[q]);
  }
}

/// Advances the contacts 0..n-1 by one step: `out(k, law.update(states[k], increment(k), step, ledger))`
/// for every k, in the order of visit_bonded_first: the bond branch is taken the same way many times
/// running. Each contact sees what a loop over update() gives
/// it, bit for bit: states, responses and breaks. The ledger's tallies too, as long as no tally takes
/// terms from both groups: an intact bond adds only its break and its Eq. 9 damage, an unbonded
/// contact its slip and rolling; dashpots tally in both groups, so with ViscousDamping the damping
/// sum is taken in another order (equal to rounding).
template <class Law, class Increments, class Output, class Ledger>
void update_batch(const Law& law, std::size_t n, typename Law::State* states, Increments increment, Output out,
                  const StepContext<typename Law::Scalar>& step, Ledger& ledger) {
  Ledger local = ledger;  // a local copy: the sums stay in registers
  visit_bonded_first(
      n, [states](std::size_t k) { return Law::bonded(states[k]); },
      [&](std::size_t k) { out(k, law.update(states[k], increment(k), step, local)); });
  ledger = local;
}

}  // namespace microcontact
