/// @brief Parameter validation at the boundary: the exception and its checks (docs/using.md).
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace microcontact {

/// Thrown when a parameter set is made with a value outside its allowed range.
/// The message names the parameter, its value and the range.
class invalid_parameter : public std::invalid_argument {
 public:
  invalid_parameter(std::string name, double value, const std::string& range)
      : std::invalid_argument(message(name, value, range)), name_(std::move(name)), value_(value) {}
  const std::string& name() const noexcept { return name_; }
  double value() const noexcept { return value_; }

 private:
  static std::string message(const std::string& name, double value, const std::string& range) {
    std::ostringstream s;
    s.precision(15);  // readable: -0.1, not -0.10000000000000001
    s << "invalid parameter '" << name << "' = " << value << ": must be " << range;
    return s.str();
  }
  std::string name_;
  double value_;
};

namespace detail {

template <class T>
void require_positive(const char* name, T v) {
  if (!(std::isfinite(v) && v > T(0))) throw invalid_parameter(name, double(v), "finite and > 0");
}

template <class T>
void require_non_negative(const char* name, T v) {
  if (!(std::isfinite(v) && v >= T(0))) throw invalid_parameter(name, double(v), "finite and >= 0");
}

/// A quantity derived from the parameter `name` (whose value is `given`) when the law is built: a
/// stiffness such as K_r = K_n B^2 / 12 (Eq. 4), an inverse, a product. It must be finite and a normal
/// number of T (not 0, subnormal or inf), or later products turn into 0, inf and NaN energies.
template <class T>
void require_derived(const char* name, T given, T derived, const char* what) {
  if (std::isfinite(derived) && derived >= std::numeric_limits<T>::min()) return;
  std::ostringstream s;
  s.precision(6);
  s << "such that " << what << " is finite and > 0 in this scalar (it is " << derived << ")";
  throw invalid_parameter(name, double(given), s.str());
}

template <class T>
void require_open_unit(const char* name, T v) {
  if (!(v > T(0) && v < T(1))) throw invalid_parameter(name, double(v), "in (0, 1)");
}

}  // namespace detail
}  // namespace microcontact
