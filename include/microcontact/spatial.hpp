/// @brief Umbrella header of the 3D laws on spheres, namespace microcontact::spatial (docs/laws/spatial.md).
#pragma once

#include "microcontact/spatial/absent_part.hpp"
#include "microcontact/spatial/contact_law.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/damping.hpp"
#include "microcontact/spatial/disc.hpp"
#include "microcontact/spatial/elastic_plastic.hpp"
#include "microcontact/spatial/failure.hpp"
#include "microcontact/spatial/frame.hpp"
#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/kinematics.hpp"
#include "microcontact/spatial/ledger.hpp"
#include "microcontact/spatial/part_contract.hpp"
#include "microcontact/spatial/rolling.hpp"
#include "microcontact/spatial/tangential.hpp"
#include "microcontact/spatial/twisting.hpp"
#include "microcontact/spatial/vector.hpp"
