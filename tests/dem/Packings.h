#pragma once
// Small packings shared by the engine tests.

#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "dem/Simulation.h"

namespace fj::dem::testing {

// Random placement at phi, then `steps` of frictionless damped dynamics: a packing with
// contacts (jammed when phi is well above phi_c), not necessarily fully relaxed.
inline SystemState packed(std::size_t n, double phi, std::uint64_t seed,
                          std::uint64_t steps = 3000) {
  Simulation sim(random_placement(n, phi, seed), ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  sim.run(steps);
  SystemState s = sim.state();
  s.time_origin = 0.0;
  s.step = 0;
  return s;
}

inline ContactLaw friction(double mu, TangentialRule rule = TangentialRule::kFrozen) {
  ContactLaw law;
  law.mu = mu;
  law.rule = rule;
  return law;
}

}  // namespace fj::dem::testing
