#pragma once
// The start of every packing (SPEC §4): disks placed at random, overlaps allowed.

#include <cstddef>
#include <cstdint>

#include "dem/SystemState.h"

namespace fj::dem {

// N bidisperse disks placed uniformly at random (overlaps allowed) in the square box of packing
// fraction phi, at rest, numbered in spatial order (sorted_by_cells).
SystemState random_placement(std::size_t n, double phi, std::uint64_t seed);

}  // namespace fj::dem
