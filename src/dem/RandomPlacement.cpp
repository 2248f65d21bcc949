#include "dem/RandomPlacement.h"

#include <cmath>
#include <stdexcept>

#include "dem/Random.h"
#include "dem/SpatialOrder.h"

namespace fj::dem {

SystemState random_placement(std::size_t n, double phi, std::uint64_t seed) {
  if (!(phi > 0.0 && phi < 1.0))
    throw std::invalid_argument("packing fraction must be in (0, 1)");
  SystemState s;
  s.particles = make_bidisperse(n);
  s.box.L = std::sqrt(s.particles.disk_area() / phi);
  Random rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.x[i] = (rng.uniform() - 0.5) * s.box.L;
    s.particles.y[i] = (rng.uniform() - 0.5) * s.box.L;
  }
  return sorted_by_cells(s);
}

}  // namespace fj::dem
