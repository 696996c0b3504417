// A user's own part offered to every host, exactly as docs/laws/parts.md says: the part and its
// parameter K_h are declared outside the library (../hertz_normal.hpp), and this header, named by
// MICROCONTACT_USER_PARTS, adds it to the normal slot's list. It includes part_list_base.hpp, not the
// hosts' lists, so a program may include it before or after the library.
#pragma once

#include "../hertz_normal.hpp"
#include "microcontact/part_list_base.hpp"

template <>
struct microcontact::UserParts<microcontact::Slot::normal> {
  using list = microcontact::PartList<law_test::HertzNormal>;
};
