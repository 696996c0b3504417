/// @brief Parameter validation at the boundary: the exception and its checks (docs/using.md).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace microcontact {

namespace detail {
/// `v` in the fewest digits that read back as the same T: a float's 1e38 is "1e+38", not 9.99999968e+37.
template <class T>
std::string shortest(T v) {
  char text[40];
  for (int digits = 1; digits <= std::numeric_limits<T>::max_digits10; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, double(v));
    if (!std::isfinite(v) || T(std::strtod(text, nullptr)) == v) break;
  }
  return text;
}
}  // namespace detail

/// Thrown when a parameter set is made with a value outside its allowed range.
/// The message names the parameter, its value and the range.
class invalid_parameter : public std::invalid_argument {
 public:
  invalid_parameter(std::string name, double value, const std::string& range)
      : invalid_parameter(std::move(name), value, detail::shortest(value), range) {}
  /// The same with the value as written in its own scalar (detail::shortest).
  invalid_parameter(std::string name, double value, const std::string& value_text, const std::string& range)
      : std::invalid_argument("invalid parameter '" + name + "' = " + value_text + ": must be " + range),
        name_(std::move(name)),
        value_(value) {}
  const std::string& name() const noexcept { return name_; }
  double value() const noexcept { return value_; }

 private:
  std::string name_;
  double value_;
};

namespace detail {

template <class T>
void require_positive(const char* name, T v) {
  if (!(std::isfinite(v) && v > T(0))) throw invalid_parameter(name, double(v), shortest(v), "finite and > 0");
}

template <class T>
void require_non_negative(const char* name, T v) {
  if (!(std::isfinite(v) && v >= T(0))) throw invalid_parameter(name, double(v), shortest(v), "finite and >= 0");
}

}  // namespace detail

/// A quantity derived from the parameter `name` (whose value is `given`) when the law is built: a
/// stiffness such as K_r = K_n B^2 / 12 (Eq. 4), an inverse, a product. It must be finite and a normal
/// number of T (not 0, subnormal or inf), or later products turn into 0, inf and NaN energies.
template <class T>
void require_derived(const char* name, T given, T derived, const char* what) {
  if (std::isfinite(derived) && derived >= std::numeric_limits<T>::min()) return;
  std::string it = detail::shortest(derived);
  if (std::isfinite(derived) && derived > T(0))
    it += ", subnormal: below " + detail::shortest(std::numeric_limits<T>::min());  // a nonzero below the normal range
  throw invalid_parameter(name, double(given), detail::shortest(given),
                          std::string("such that ") + what + " is finite and > 0 in this scalar (it is " + it + ")");
}

}  // namespace microcontact
