/// @brief Umbrella header: the whole library (docs/README.md).
#pragma once

#include "microcontact/bond_strength.hpp"
#include "microcontact/contact_law.hpp"
#include "microcontact/coupling.hpp"
#include "microcontact/damping.hpp"
#include "microcontact/error.hpp"
#include "microcontact/failure.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/kinematics.hpp"
#include "microcontact/ledger.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_contract.hpp"
#include "microcontact/part_list.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/tangential.hpp"
#include "microcontact/time_step.hpp"
