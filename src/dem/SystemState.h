#pragma once
// Everything needed to continue a run exactly: the disks, the box, the clock, and the
// tangential history of every contact. This is what a state artifact stores.

#include <cstdint>
#include <vector>

#include "dem/Box.h"
#include "dem/Particles.h"

namespace fj::dem {

struct Contact {
  std::uint32_t i, j;  // i < j
  double delta;        // tangential spring (SPEC §2)
};

// The clock is t = time_origin + step * dt, kept as three numbers so that a run restored from
// a state continues on exactly the same time grid. Momenta live at half steps of this dt.
struct SystemState {
  Particles particles;
  Box box;
  double dt = 0.05;
  double time_origin = 0.0;
  std::uint64_t step = 0;
  std::vector<Contact> contacts;  // pairs with overlap > 0, sorted by (i, j)

  double time() const { return time_origin + static_cast<double>(step) * dt; }
  double packing_fraction() const { return particles.disk_area() / box.area(); }
};

}  // namespace fj::dem
