/// @brief The contact (bond) disc of radius R: its parameter and section constants (docs/laws/spatial.md).
#pragma once

#include "microcontact/error.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {
namespace parameters {
inline constexpr ParameterDeclaration bond_radius{
    "bond_radius", "R_b", "m", 2e-4, Range::positive, "radius of the contact (bond) disc (3D rolling and twisting)"};
}  // namespace parameters

namespace spatial {

/// Springs spread over a disc of radius R: A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2, so that with
/// k = K / A per unit area the bending stiffness k_n I = K_n R^2 / 4 and the twisting one k_s J = K_s R^2 / 2.
template <class T>
struct Disc {
  T radius;                   ///< R, m
  T bending_factor;           ///< I / A = R^2 / 4, m^2
  T inverse_bending_factor;   ///< 4 / R^2, 1/m^2
  T twisting_factor;          ///< J / A = R^2 / 2, m^2
  T inverse_twisting_factor;  ///< 2 / R^2, 1/m^2

  explicit Disc(const Parameters<T>& p)
      : radius(p[parameters::bond_radius]),
        bending_factor(radius * radius / T(4)),
        inverse_bending_factor(T(4) / (radius * radius)),
        twisting_factor(radius * radius / T(2)),
        inverse_twisting_factor(T(2) / (radius * radius)) {
    require_derived("bond_radius", radius, bending_factor, "R^2 / 4");
    require_derived("bond_radius", radius, inverse_bending_factor, "4 / R^2");
  }
};

}  // namespace spatial
}  // namespace microcontact
