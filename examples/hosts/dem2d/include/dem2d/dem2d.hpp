/// @brief Umbrella header of the reference 2D integrator (docs/integrator.md).
#pragma once

#include "dem2d/archive.hpp"
#include "dem2d/cell_list.hpp"
#include "dem2d/checkpoint.hpp"
#include "dem2d/contact_list.hpp"
#include "dem2d/energy.hpp"
#include "dem2d/leapfrog.hpp"
#include "dem2d/local_damping.hpp"
#include "dem2d/microcrack.hpp"
#include "dem2d/neighbours.hpp"
#include "dem2d/particles.hpp"
#include "dem2d/wall.hpp"
#include "dem2d/walls.hpp"
#include "dem2d/world.hpp"
