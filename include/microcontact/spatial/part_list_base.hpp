/// @brief What a header of a user's own 3D parts (MICROCONTACT_USER_PARTS) needs: the UserParts of the 3D slots it
/// specialises (docs/laws/spatial.md). It offers no host's list, so a user's code may include that header before or
/// after the library, as for the planar slots (microcontact/part_list_base.hpp).
#pragma once

#include "microcontact/part_list_base.hpp"
#include "microcontact/spatial/absent_part.hpp"

namespace microcontact::spatial {

/// A user's own parts of the 3D slot S, offered by every 3D host after the bundled ones, e.g. `template <> struct
/// microcontact::spatial::UserParts<microcontact::spatial::Slot::twisting> { using list =
/// microcontact::PartList<my::Twisting>; };`. A user's 3D normal part goes into the planar normal slot
/// (microcontact::UserParts<Slot::normal>), which the 3D laws share. Each name must be new to its slot.
template <Slot S>
struct UserParts {
  using list = PartList<>;
};

}  // namespace microcontact::spatial
