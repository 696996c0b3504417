/// @brief The elastic-perfectly-plastic spring shared by the slider and the roller (docs/laws/energy.md).
#pragma once

#include <algorithm>

namespace microcontact::detail {

/// Return-map of an incremental spring: `trial` = old + stiffness * increment is
/// clamped to [-limit, limit]. Returns the new force and adds to `dissipated` the
/// work of the plastic increment at the step's average force, <F> (F_trial - F_new) / k,
/// as in An et al. (2018) Eqs. 15-16. It is never negative: a single increment that
/// reverses the force past zero and also slips is counted as zero.
template <class T>
T elastic_plastic(T old, T trial, T limit, T inverse_stiffness, T& dissipated) noexcept {
  const T clamped = std::clamp(trial, -limit, limit);
  const T plastic = (trial - clamped) * inverse_stiffness;
  dissipated = std::max(T(0), T(0.5) * (old + clamped) * plastic);
  return clamped;
}

}  // namespace microcontact::detail
