// Compiled (syntax only) by the tests "Parts: a user's parts header included before/after the library ...",
// with MICROCONTACT_USER_PARTS naming user_parts.hpp: the program includes that header first with
// USER_PARTS_FIRST, after the library without; either way the hosts' lists offer its part.
#ifdef USER_PARTS_FIRST
#include MICROCONTACT_USER_PARTS
#endif
#include "microcontact/microcontact.hpp"
#ifndef USER_PARTS_FIRST
#include MICROCONTACT_USER_PARTS
#endif

static_assert(microcontact::NormalParts::names_a_part("hertz"), "the hosts offer the user's part");
