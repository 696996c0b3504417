// A user's own normal parts, named by MICROCONTACT_USER_PARTS for the biaxial options' tests: a bonded one with a
// parameter of its own, which --bond offers (and --tension_share with it), and the Hertz part of tests/laws (no bond),
// which --bond refuses.
#pragma once

#include "../../laws/hertz_normal.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/part_list_base.hpp"

namespace user_bond {

/// The part's own parameter, declared here, outside the library (docs/laws/parts.md).
inline constexpr microcontact::ParameterDeclaration tension_share{
    "tension_share", "s_t", "1", 1.0, microcontact::Range::positive, "tensile strength / R_nb of the user's bond"};

/// The paper's bonded normal part, whose tension strength is s_t R_nb (the paper's at s_t = 1).
template <class T>
class UserBond : public microcontact::BondedNormal<T> {
 public:
  static constexpr const char* name = "user_bond";
  static constexpr microcontact::ParameterList reads =
      microcontact::BondedNormal<T>::reads | microcontact::ParameterList{tension_share};
  explicit UserBond(const microcontact::Parameters<T>& p)
      : microcontact::BondedNormal<T>(p), share_(p[tension_share]) {}
  bool breaks(const typename microcontact::BondedNormal<T>::State&, T fn,
              const microcontact::Coupling<T>& c) const noexcept {
    return fn < -share_ * c.rnb;
  }

 private:
  T share_;
};

}  // namespace user_bond

template <>
struct microcontact::UserParts<microcontact::Slot::normal> {
  using list = microcontact::PartList<law_test::HertzNormal, user_bond::UserBond>;
};
