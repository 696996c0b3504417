/// @brief Parameters owned by the parts that read them: each declared once, with its name, symbol, unit,
/// default, range and meaning; a law's list is the union of its parts' (docs/laws/parts.md).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "microcontact/error.hpp"

namespace microcontact {

/// The range a parameter's value must lie in.
enum class Range { positive, non_negative, open_unit, unit_from_zero };  ///< unit_from_zero: [0, 1)

/// What a host does with a parameter: a `constant` is set once, in Parameters, before the law is built;
/// a `scene` input (R_nb) is handed to the law each step (StepContext), a number, a host's variable or
/// Eq. 12 of the sample's strain (bond_strength.hpp).
enum class Kind { constant, scene };

/// One parameter, declared once, by the part that reads it (or, for a scene input, beside the
/// quantity it is). Its `name` is the one every host uses: the option `--name` of the command-line
/// tools, the keyword of the LAMMPS pair style, the key of JSON outputs and the column of CSV outputs.
struct ParameterDeclaration {
  const char* name;
  const char* symbol;  ///< as the paper writes it
  const char* unit;    ///< SI
  double default_value;
  Range range;
  const char* meaning;
  Kind kind = Kind::constant;
};

namespace detail {
constexpr bool same_name(const char* a, const char* b) noexcept {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}
}  // namespace detail

/// The parameters a part reads (`Part::reads`), or a law's union of them, in the order first listed.
/// Holds the declarations by address: a part lists its own, and the parts of one slot that read the
/// same parameter list the same declaration.
class ParameterList {
 public:
  static constexpr std::size_t capacity = 24;
  constexpr ParameterList() = default;
  template <class... D>
  constexpr explicit ParameterList(const ParameterDeclaration& first, const D&... rest) {
    add(first);
    (add(rest), ...);
  }

  constexpr std::size_t size() const noexcept { return size_; }
  constexpr const ParameterDeclaration* const* begin() const noexcept { return items_.data(); }
  constexpr const ParameterDeclaration* const* end() const noexcept { return items_.data() + size_; }

  /// The declaration named `name`, or nullptr.
  constexpr const ParameterDeclaration* find(std::string_view name) const noexcept {
    for (std::size_t i = 0; i < size_; ++i)
      if (name == items_[i]->name) return items_[i];
    return nullptr;
  }
  constexpr bool contains(const ParameterDeclaration& d) const noexcept { return find(d.name) == &d; }

  /// The union: `other`'s declarations not already here, appended in their order.
  constexpr ParameterList operator|(const ParameterList& other) const noexcept {
    ParameterList joined = *this;
    for (const ParameterDeclaration* d : other) joined.add(*d);
    return joined;
  }
  /// False when two different declarations share a name (two parts that each declare their own
  /// "kn", say): a law of such parts could not tell a host which one is meant.
  constexpr bool names_unique() const noexcept { return unique_; }

 private:
  constexpr void add(const ParameterDeclaration& d) noexcept {
    for (std::size_t i = 0; i < size_; ++i) {
      if (items_[i] == &d) return;
      if (detail::same_name(items_[i]->name, d.name)) unique_ = false;
    }
    if (size_ < capacity) items_[size_++] = &d;
  }
  std::array<const ParameterDeclaration*, capacity> items_{};
  std::size_t size_ = 0;
  bool unique_ = true;
};

/// The text of a range, as error messages and help texts give it.
constexpr const char* range_text(Range r) noexcept {
  return r == Range::positive       ? "finite and > 0"
         : r == Range::non_negative ? "finite and >= 0"
         : r == Range::open_unit    ? "in (0, 1)"
                                    : "in [0, 1)";
}

/// Throws invalid_parameter, naming the parameter, unless `v` is in its declared range.
template <class T>
void require(const ParameterDeclaration& d, T v) {
  const bool ok = d.range == Range::positive       ? std::isfinite(v) && v > T(0)
                  : d.range == Range::non_negative ? std::isfinite(v) && v >= T(0)
                  : d.range == Range::open_unit    ? v > T(0) && v < T(1)
                                                   : v >= T(0) && v < T(1);
  if (!ok) throw invalid_parameter(d.name, double(v), detail::shortest(v), range_text(d.range));
}

/// The values of a law's constant parameters, by declaration: a value not given is the declaration's
/// default. One set may serve several laws (each reads what its parts declare); the law checks the
/// values it reads when it is built. Read only at construction: nothing here is on the hot path.
template <class T>
class Parameters {
 public:
  Parameters() = default;
  template <class U>
  explicit Parameters(const Parameters<U>& other) : damping_no_tension(other.damping_no_tension) {
    for (const auto& [name, value] : other.given()) values_[name] = T(value);
  }

  /// The value of `d`: the one given, or the default.
  T operator[](const ParameterDeclaration& d) const {
    const auto it = values_.find(d.name);
    return it == values_.end() ? T(d.default_value) : it->second;
  }
  /// Gives `d` the value `value` (checked when a law that reads it is built); returns *this.
  Parameters& set(const ParameterDeclaration& d, T value) {
    values_[d.name] = value;
    return *this;
  }
  /// The values given, by name.
  const std::map<std::string, T, std::less<>>& given() const noexcept { return values_; }

  /// Dashpots: an unbonded total normal force (spring + dashpot) stays >= 0 (damping.hpp). A switch of
  /// the library's interface, not a host's parameter.
  bool damping_no_tension = true;

 private:
  std::map<std::string, T, std::less<>> values_;
};

/// Checks each constant parameter of `reads` in `p` against its declaration; throws invalid_parameter.
template <class T>
void require(const Parameters<T>& p, const ParameterList& reads) {
  for (const ParameterDeclaration* d : reads)
    if (d->kind == Kind::constant) require(*d, p[*d]);
}

}  // namespace microcontact
