/// @brief Normal parts: linear (no tension) and bonded linear, Eq. 1 (docs/laws/normal.md).
#pragma once

#include "microcontact/elastic_plastic.hpp"
#include "microcontact/error.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

/// F_n = K_n u_n in compression, zero in tension (the divider), Eq. 1.
template <class T>
class LinearNormal {
 public:
  static constexpr bool bonded = false;
  struct State {
    T fn = T(0);  ///< normal spring force, N (positive = compression)
  };

  explicit LinearNormal(const Parameters<T>& p) : kn_(p.kn), inverse_kn_(T(1) / p.kn) {
    detail::require_positive("kn", p.kn);
  }

  T stiffness() const noexcept { return kn_; }
  /// Eq. 1. Tension is carried only while a bond of a bonded normal part is intact.
  T force(T overlap, bool tension_allowed) const noexcept {
    const T f = kn_ * overlap;
    return tension_allowed ? f : detail::positive_part(f);
  }
  static constexpr bool breaks(T, T) noexcept { return false; }
  T energy(const State& s) const noexcept { return T(0.5) * s.fn * s.fn * inverse_kn_; }

 private:
  T kn_;
  T inverse_kn_;
};

/// Eq. 1 with a bond: tension allowed while -F_n <= R_nb; strictly beyond it the
/// bond breaks (tensile failure) and the divider holds F_n >= 0 from then on.
template <class T>
class BondedNormal : public LinearNormal<T> {
 public:
  static constexpr bool bonded = true;
  using LinearNormal<T>::LinearNormal;
  static constexpr bool breaks(T fn, T bond_strength) noexcept { return fn < -bond_strength; }
};

}  // namespace microcontact
