// Compiled (syntax only) by the tests "Parts: ... named ...": a user's rolling parts, specialised before the
// hosts' lists as a header named by MICROCONTACT_USER_PARTS would. With CLASH_BUNDLED the first is named like
// the bundled plastic part, with CLASH_USER the second like the first; the build must stop with the message
// that says so. Without either it compiles and the lists offer both.
#include "microcontact/part_list_base.hpp"
#include "microcontact/rolling.hpp"

namespace user_part {

template <class T>
struct MyPlastic : microcontact::PlasticRolling<T> {
  using microcontact::PlasticRolling<T>::PlasticRolling;
#ifdef CLASH_BUNDLED
  static constexpr const char* name = "plastic";
#else
  static constexpr const char* name = "my_plastic";
#endif
};

template <class T>
struct MySimplified : microcontact::SimplifiedRolling<T> {
  using microcontact::SimplifiedRolling<T>::SimplifiedRolling;
#ifdef CLASH_USER
  static constexpr const char* name = "my_plastic";
#else
  static constexpr const char* name = "my_simplified";
#endif
};

}  // namespace user_part

template <>
struct microcontact::UserParts<microcontact::Slot::rolling> {
  using list = microcontact::PartList<user_part::MyPlastic, user_part::MySimplified>;
};

#include "microcontact/part_list.hpp"

#if !defined(CLASH_BUNDLED) && !defined(CLASH_USER)
static_assert(microcontact::RollingParts::size == 7 && microcontact::RollingParts::names_a_part("my_plastic") &&
                  microcontact::RollingParts::names_a_part("my_simplified"),
              "the hosts offer the user's parts after the bundled ones");
#endif
