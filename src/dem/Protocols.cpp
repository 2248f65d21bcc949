#include "dem/Protocols.h"

#include <cmath>
#include <sstream>

#include "dem/Observables.h"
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

RelaxResult relax(Simulation& sim, const RelaxSettings& settings) {
  const std::size_t n = sim.particles().size();
  const double dt = sim.settings().dt;
  for (std::uint64_t k = 1; k <= settings.max_steps; ++k) {
    sim.step();
    const double T = temperature(sim.sample(), n);
    if (settings.progress && settings.report_every && k % settings.report_every == 0)
      settings.progress(k, T);
    if (static_cast<double>(k) * dt >= settings.min_time && T < settings.temperature_threshold)
      return {k, T};
  }
  std::ostringstream msg;
  msg << "relaxation did not reach T < " << settings.temperature_threshold << " within "
      << settings.max_steps << " steps (t = " << static_cast<double>(settings.max_steps) * dt
      << "): T = " << temperature(sim.sample(), n) << " at the last step";
  throw RelaxationError(msg.str());
}

double packing_fraction(const Simulation& sim) {
  return sim.particles().disk_area() / sim.box().area();
}

void compress_to(Simulation& sim, double phi_new) {
  if (!(phi_new > 0.0 && phi_new < 1.0))
    throw std::invalid_argument("packing fraction must be in (0, 1)");
  sim.rescale(std::sqrt(packing_fraction(sim) / phi_new));
}

}  // namespace fj::dem
