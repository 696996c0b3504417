// Compiled (syntax only) by the tests "Spatial part lists: a user's twisting part ...": a user's 3D twisting part,
// specialised before the hosts' lists as a header named by MICROCONTACT_USER_PARTS would. With CLASH_BUNDLED it is
// named like the bundled plastic part and the build must stop with the message that says so; without it compiles
// and the 3D lists offer it after the bundled ones.
#include "microcontact/spatial/part_list_base.hpp"
#include "microcontact/spatial/twisting.hpp"

namespace user_part {

template <class T>
struct MyTwisting : microcontact::spatial::PlasticTwisting<T> {
  using microcontact::spatial::PlasticTwisting<T>::PlasticTwisting;
#ifdef CLASH_BUNDLED
  static constexpr const char* name = "plastic";
#else
  static constexpr const char* name = "my_twisting";
#endif
};

}  // namespace user_part

template <>
struct microcontact::spatial::UserParts<microcontact::spatial::Slot::twisting> {
  using list = microcontact::PartList<user_part::MyTwisting>;
};

#include "microcontact/spatial/part_list.hpp"

#ifndef CLASH_BUNDLED
static_assert(microcontact::spatial::TwistingParts::size == 4 &&
                  microcontact::spatial::TwistingParts::names_a_part("my_twisting"),
              "the 3D hosts offer the user's twisting part after the bundled ones");
#endif
