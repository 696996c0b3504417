/// @brief The elastic-perfectly-plastic spring shared by the slider and the roller (docs/laws/energy.md).
#pragma once

#include <algorithm>
#include <cmath>

namespace microcontact::detail {

/// max(x, 0), exact for finite x, written without a comparison: g++ 12 compiles max(x, T(0)) to a
/// branch, which mispredicts on a batch that mixes signs (tension and compression, slip and stick).
template <class T>
T positive_part(T x) noexcept {
  return T(0.5) * (x + std::abs(x));
}

}  // namespace microcontact::detail

namespace microcontact {

/// Return-map of an incremental spring, for the bundled parts and a user's own (docs/laws/parts.md): `trial` = old +
/// stiffness * increment is clamped to [-limit, limit]. Returns the new force and adds to `dissipated` the work of the
/// plastic increment at the step's average force, <F> (F_trial - F_new) / k, as in An et al. (2018) Eqs. 15-16. It is
/// never negative: a single increment that reverses the force past zero and also slips is counted as zero.
template <class T>
T elastic_plastic(T old, T trial, T limit, T inverse_stiffness, T& dissipated) noexcept {
  const T clamped = std::clamp(trial, -limit, limit);
  const T plastic = (trial - clamped) * inverse_stiffness;
  dissipated = detail::positive_part(T(0.5) * (old + clamped) * plastic);
  return clamped;
}

}  // namespace microcontact
