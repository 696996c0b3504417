/// @brief The vector elastic-perfectly-plastic spring of the 3D slider and roller (docs/laws/spatial.md).
#pragma once

#include "microcontact/elastic_plastic.hpp"
#include "microcontact/spatial/vector.hpp"

namespace microcontact::spatial {

/// Return map of a vector spring: a trial longer than `limit` is scaled back onto the circle of radius
/// `limit` (the direction kept). Adds the work of the plastic increment at the step's average force,
/// <F> . (F_trial - F_new) / k, as the planar elastic_plastic (never negative); for the bundled parts and a user's own.
template <class T>
Vector3<T> elastic_plastic(const Vector3<T>& old, const Vector3<T>& trial, T limit, T inverse_stiffness,
                           T& dissipated) noexcept {
  const T length = trial.norm();
  if (!(length > limit)) {
    dissipated = T(0);
    return trial;
  }
  const Vector3<T> clamped = trial * (limit / length);
  dissipated = microcontact::detail::positive_part(T(0.5) * (old + clamped).dot(trial - clamped) * inverse_stiffness);
  return clamped;
}

}  // namespace microcontact::spatial
