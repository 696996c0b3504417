/// @brief What the parts of one 3D contact see of each other during an update (docs/laws/spatial.md).
#pragma once

#include "microcontact/coupling.hpp"
#include "microcontact/spatial/frame.hpp"

namespace microcontact::spatial {

/// The planar Coupling (normal force and stiffness, bond; the normal parts read only that base) plus
/// what the 3D slots share: the tangential stiffness (the twisting spring's K_t = K_s R^2 / 2), the
/// two shares of the bond disc's edge shear stress (the combined shear-twist criterion, read by the
/// bonded tangential and twisting parts) and the frame of the step. Filled by ContactLaw in the order
/// normal, tangential, rolling, twisting; the edge shares after all trials, while the bond holds.
template <class T>
struct Coupling : microcontact::Coupling<T> {
  T ks = T(0);          ///< K_s of the tangential part at this step, N/m (0 without one)
  T ks_inverse = T(0);  ///< 1 / K_s, m/N (0 without a tangential part)
  T shear_bond = T(0);  ///< |F_s| of a bonded tangential part's trial, N (0 otherwise)
  T twist_bond = T(0);  ///< a bonded twisting part's trial as an edge-shear force, sqrt(2) |M_t| / R, N (0 otherwise)
  Frame<T> frame;       ///< n and the spin of this step, for carrying stored vectors
};

}  // namespace microcontact::spatial
