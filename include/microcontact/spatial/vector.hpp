/// @brief 3D vectors: Eigen's for the kinematics, a plain triple for the per-contact state (docs/laws/spatial.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <type_traits>

namespace microcontact::spatial {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

/// A vector as a part's State keeps it: three scalars, trivially copyable (an Eigen matrix is not
/// guaranteed to be), so that a host may memcpy the state into its own history arrays.
template <class T>
struct Stored3 {
  T x = T(0), y = T(0), z = T(0);

  Vector3<T> vector() const noexcept { return {x, y, z}; }
  static Stored3 of(const Vector3<T>& v) noexcept { return {v.x(), v.y(), v.z()}; }
};
static_assert(std::is_trivially_copyable_v<Stored3<double>> && std::is_trivially_copyable_v<Stored3<float>>);

}  // namespace microcontact::spatial
