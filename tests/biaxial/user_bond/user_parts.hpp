// A user's own normal parts, named by MICROCONTACT_USER_PARTS for the biaxial options' tests: a bonded one, which
// --bond offers, and the Hertz part of tests/laws (no bond), which --bond refuses.
#pragma once

#include "../../laws/hertz_normal.hpp"
#include "microcontact/normal.hpp"

namespace user_bond {

/// The paper's bonded normal part under a name of its own.
template <class T>
struct UserBond : microcontact::BondedNormal<T> {
  using microcontact::BondedNormal<T>::BondedNormal;
  static constexpr const char* name = "user_bond";
};

}  // namespace user_bond

template <>
struct microcontact::UserParts<microcontact::Slot::normal> {
  using list = microcontact::PartList<law_test::HertzNormal, user_bond::UserBond>;
};
