/// @brief Carrying a stored tangent vector into the contact plane of the current step (docs/laws/spatial.md).
#pragma once

#include <cmath>

#include "microcontact/spatial/vector.hpp"

namespace microcontact::spatial {

/// The contact frame of one step as the vector parts need it: the current normal n and the turn of
/// the pair about it over the step (Increment::frame_spin), its cosine and sine taken once per step.
template <class T>
struct Frame {
  Vector3<T> normal = Vector3<T>::UnitX();
  T cos_spin = T(1);
  T sin_spin = T(0);

  static Frame of(const Vector3<T>& n, T spin) noexcept { return {n, std::cos(spin), std::sin(spin)}; }

  /// A stored tangent vector v carried into the current tangent plane: (a) projected onto the plane
  /// normal to n, (b) turned about n by the spin, v cos(phi) + (n x v) sin(phi) (Rodrigues in the
  /// plane), (c) rescaled to its old length |v|. A rigid rotation of the pair changes no magnitude and
  /// so no stored energy; zero stays zero, and a v along n (no tangent direction left) becomes zero.
  Vector3<T> carry(const Vector3<T>& v) const noexcept {
    const Vector3<T> p = v - v.dot(normal) * normal;
    Vector3<T> q = cos_spin * p + sin_spin * normal.cross(p);
    const T turned2 = q.squaredNorm();
    if (!(turned2 > T(0))) return Vector3<T>::Zero();
    // Rescaled last, so that neither the projection nor the rounding of cos^2 + sin^2 (the same in every
    // step of a steady spin) can drift the length.
    q *= std::sqrt(v.squaredNorm() / turned2);
    return q;
  }
};

/// A part's stored vector carried into this step's frame, written back (the old value its return map
/// and its dissipation see) and returned.
template <class T>
Vector3<T> carry_stored(Stored3<T>& stored, const Frame<T>& frame) noexcept {
  const Vector3<T> carried = frame.carry(stored.vector());
  stored = Stored3<T>::of(carried);
  return carried;
}

}  // namespace microcontact::spatial
