/// @brief The check mode: MICROCONTACT_CHECK catches non-finite increments and forces in update (docs/using.md).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace microcontact {

/// True when the host compiles with -DMICROCONTACT_CHECK (off by default: the hot path then has no check).
#ifdef MICROCONTACT_CHECK
inline constexpr bool checked = true;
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

/// Aborts through check_failed unless `value` is finite (and >= 0 when `non_negative`).
template <class T, class Law>
void check(const char* quantity, T value, const void* state, bool non_negative = false) noexcept {
  if (!(std::isfinite(value) && (!non_negative || value >= T(0))))
    check_failed(quantity, double(value), Law::name(), state);
}

}  // namespace detail
}  // namespace microcontact
