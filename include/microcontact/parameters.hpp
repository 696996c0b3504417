/// @brief The parameters of the laws, declared once: name, symbol, unit, default, range and meaning (docs/laws/).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "microcontact/error.hpp"

namespace microcontact {

/// Every parameter a part may read. The order is the table's below.
enum class Parameter : unsigned { kn, ks, mu, rtb, rnb, width, residual, zeta_n, zeta_s };

/// The range a parameter's value must lie in.
enum class Range { positive, non_negative, open_unit };

/// One parameter, declared once. Its `name` is the one every host uses: the field of Parameters, the
/// option `--name` of the command-line tools, the keyword of the LAMMPS pair style, the key of JSON
/// outputs and the column of CSV outputs.
struct ParameterDeclaration {
  Parameter id;
  const char* name;
  const char* symbol;  ///< as the paper writes it
  const char* unit;    ///< SI
  double default_value;
  Range range;
  const char* meaning;
};

/// The declarations. Defaults: An et al. (2018), Table 3 (R_nb: Eq. 12 at zero strain, which
/// Table 3 rounds to 10 kN). R_nb is a scene quantity: a host hands it to the law each step
/// (StepContext::rnb, bond_strength.hpp), so it is not a field of Parameters.
inline constexpr std::array<ParameterDeclaration, 9> parameter_table{{
    {Parameter::kn, "kn", "K_n", "N/m", 6.2e8, Range::positive, "normal stiffness (Eq. 1)"},
    {Parameter::ks, "ks", "K_s", "N/m", 6.2e8, Range::positive, "tangential stiffness (Eq. 2)"},
    {Parameter::mu, "mu", "mu", "1", 0.3, Range::non_negative, "friction coefficient (Eq. 2's slider)"},
    {Parameter::rtb, "rtb", "R_tb", "N", 1e4, Range::non_negative, "tangential bond strength (Eq. 2)"},
    {Parameter::rnb, "rnb", "R_nb", "N", 10410, Range::non_negative, "normal bond strength (Eqs. 1, 9-12)"},
    {Parameter::width, "width", "B", "m", 4e-4, Range::positive, "contact (bond) width (Eqs. 3-11)"},
    {Parameter::residual, "residual", "-", "1", 1e-4, Range::open_unit,
     "share of M_0 at which Eq. 9's softening bond breaks (Eq. 10 reaches 0.7 %)"},
    {Parameter::zeta_n, "zeta_n", "zeta_n", "1", 0, Range::non_negative, "normal damping ratio (dashpot)"},
    {Parameter::zeta_s, "zeta_s", "zeta_s", "1", 0, Range::non_negative, "tangential damping ratio (dashpot)"},
}};

constexpr const ParameterDeclaration& declaration(Parameter p) noexcept { return parameter_table[unsigned(p)]; }

/// The declaration named `name`, or nullptr.
inline const ParameterDeclaration* find_parameter(const std::string& name) noexcept {
  for (const auto& d : parameter_table)
    if (name == d.name) return &d;
  return nullptr;
}

/// A set of parameters: those a part reads (`Part::reads`), or a law's union of them.
class ParameterSet {
 public:
  constexpr ParameterSet() = default;
  template <class... P>
  constexpr explicit ParameterSet(Parameter first, P... rest) : bits_(bit(first) | (0u | ... | bit(rest))) {}
  constexpr bool contains(Parameter p) const noexcept { return (bits_ & bit(p)) != 0; }
  constexpr ParameterSet operator|(ParameterSet other) const noexcept { return ParameterSet(bits_ | other.bits_); }
  constexpr bool operator==(ParameterSet other) const noexcept { return bits_ == other.bits_; }

 private:
  constexpr explicit ParameterSet(unsigned bits) : bits_(bits) {}
  static constexpr unsigned bit(Parameter p) noexcept { return 1u << unsigned(p); }
  unsigned bits_ = 0;
};

/// The text of a range, as error messages and help texts give it.
constexpr const char* range_text(Range r) noexcept {
  return r == Range::positive ? "finite and > 0" : r == Range::non_negative ? "finite and >= 0" : "in (0, 1)";
}

/// Throws invalid_parameter, naming the parameter, unless `v` is in its declared range.
template <class T>
void require(Parameter p, T v) {
  const ParameterDeclaration& d = declaration(p);
  const bool ok = d.range == Range::positive       ? std::isfinite(v) && v > T(0)
                  : d.range == Range::non_negative ? std::isfinite(v) && v >= T(0)
                                                   : v > T(0) && v < T(1);
  if (!ok) throw invalid_parameter(d.name, double(v), detail::shortest(v), range_text(d.range));
}

/// One flat parameter set shared by all parts; each part reads the fields in its `reads`. The law
/// checks them against their declarations once, when it is constructed.
template <class T>
struct Parameters {
  T kn = T(declaration(Parameter::kn).default_value);              ///< K_n, N/m (Eq. 1)
  T ks = T(declaration(Parameter::ks).default_value);              ///< K_s, N/m (Eq. 2)
  T mu = T(declaration(Parameter::mu).default_value);              ///< friction coefficient, 1
  T rtb = T(declaration(Parameter::rtb).default_value);            ///< R_tb, tangential bond strength, N (Eq. 2)
  T width = T(declaration(Parameter::width).default_value);        ///< B, contact width, m (Eqs. 3-11)
  T residual = T(declaration(Parameter::residual).default_value);  ///< Eq. 9's breaking share of M_0, 1
  T zeta_n = T(declaration(Parameter::zeta_n).default_value);      ///< normal damping ratio, 1
  T zeta_s = T(declaration(Parameter::zeta_s).default_value);      ///< tangential damping ratio, 1
  bool damping_no_tension = true;  ///< dashpots: an unbonded total normal force (spring + dashpot) stays >= 0

  /// The field of a declared parameter; nullptr for R_nb, which is not one (StepContext::rnb).
  T* field(Parameter p) noexcept {
    switch (p) {
      case Parameter::kn:
        return &kn;
      case Parameter::ks:
        return &ks;
      case Parameter::mu:
        return &mu;
      case Parameter::rtb:
        return &rtb;
      case Parameter::width:
        return &width;
      case Parameter::residual:
        return &residual;
      case Parameter::zeta_n:
        return &zeta_n;
      case Parameter::zeta_s:
        return &zeta_s;
      case Parameter::rnb:
        break;
    }
    return nullptr;
  }
  const T* field(Parameter p) const noexcept { return const_cast<Parameters*>(this)->field(p); }
};

/// Checks each field of `p` that `reads` names against its declaration; throws invalid_parameter.
template <class T>
void require(const Parameters<T>& p, ParameterSet reads) {
  for (const auto& d : parameter_table)
    if (reads.contains(d.id) && p.field(d.id)) require(d.id, *p.field(d.id));
}

}  // namespace microcontact
