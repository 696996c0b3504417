/// @brief The check mode: MICROCONTACT_CHECK catches non-finite increments and forces in update (docs/using.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>

namespace microcontact {

/// True when the host compiles with -DMICROCONTACT_CHECK (off by default: the hot path then has no check).
#ifdef MICROCONTACT_CHECK
inline constexpr bool checked = true;
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__ && !defined(MICROCONTACT_CHECK_FAST_MATH)
#pragma GCC warning \
    "MICROCONTACT_CHECK under -ffast-math: the checks read finiteness from the bits, but the laws' own NaN handling \
(Eq. 12's clamp) is not reliable there; build without -ffast-math, or define MICROCONTACT_CHECK_FAST_MATH to accept"
#endif
#else
inline constexpr bool checked = false;
#endif

namespace detail {

/// A failed check in ContactLaw::update, which is noexcept: names the quantity, its value, the law and
/// the contact (the address of its State: &history[k] - history.data() is the host's index), then aborts.
[[noreturn, gnu::cold, gnu::noinline]] inline void check_failed(const char* quantity, double value,
                                                                const std::string& law, const void* state) noexcept {
  std::fprintf(stderr,
               "microcontact: MICROCONTACT_CHECK: %s = %g in ContactLaw::update of the contact with State at %p (%s)\n",
               quantity, std::isnan(value) ? std::fabs(value) : value, state, law.c_str());  // nan, not -nan
  std::abort();
}

/// Whether `value` is finite, read from its bits: under -ffast-math std::isfinite may be folded to true.
template <class T>
bool finite_bits(T value) noexcept {
  static_assert(std::is_floating_point_v<T> && (sizeof(T) == 4 || sizeof(T) == 8), "float or double");
  using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr Bits exponent = sizeof(T) == 4 ? Bits(0x7f800000u) : Bits(0x7ff0000000000000ull);
  Bits bits;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits & exponent) != exponent;
}

/// Aborts through check_failed unless `value` is finite (and >= 0 when `non_negative`).
template <class T, class Law>
void check(const char* quantity, T value, const void* state, bool non_negative = false) noexcept {
  if (!(finite_bits(value) && (!non_negative || value >= T(0))))
    check_failed(quantity, double(value), Law::name(), state);
}

/// A strength of Eq. 12 (or any R_nb of a scene variable) asked for at a NaN or infinite strain in the
/// check mode: the clamp would give a finite R_nb and a bond could break for no reason. Aborts.
[[noreturn, gnu::cold, gnu::noinline]] inline void strain_failed(const char* who, double strain) noexcept {
  std::fprintf(stderr, "microcontact: MICROCONTACT_CHECK: strain = %g handed to %s: R_nb of it is not defined\n",
               std::isnan(strain) ? std::fabs(strain) : strain, who);
  std::abort();
}

}  // namespace detail
}  // namespace microcontact
