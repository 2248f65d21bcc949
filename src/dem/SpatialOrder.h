#pragma once
// Relabelling of the disks in spatial order. Labels are arbitrary physically, but the engine is
// much faster when neighbours have nearby indices: the pair data of a particle then stays in
// one core's cache, and the threads, which take contiguous index ranges, share only the pairs
// along the borders of their strips of the box.

#include "dem/SystemState.h"

namespace fj::dem {

// The state with its disks renumbered by cell, rows of cells of side >= `cell` from the bottom
// of the box to the top and each row from left to right; contacts are renumbered with them.
// Ties keep the old order, so the result is a function of the state alone.
SystemState sorted_by_cells(const SystemState& s, double cell = 1.0);

}  // namespace fj::dem
