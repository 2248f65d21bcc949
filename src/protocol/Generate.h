#pragma once
// The generate protocol (SPEC §4): N disks placed uniformly at random at phi_I from a seed, then
// relaxed by the damped dynamics, without shear and without friction (friction enters with
// compression, so that every mu starts from the same relaxed placement), until T < T_th.

#include <cstdint>

#include "dem/Relaxation.h"
#include "dem/Simulation.h"

namespace fj::protocol {

struct GenerateSpec {
  std::size_t n = 1000;
  double phi_initial = 0.75;
  std::uint64_t seed = 1;
  // The normal law (model.kn, model.eta_n): without friction kt, eta_t and the tangential rule
  // play no part.
  double kn = 1.0;
  double eta_n = 1.0;
  dem::IntegratorSettings integrator;
  dem::RelaxSettings relax;  // T_th, t_relax_min, step cap; progress reporting
};

// The relaxed state, renumbered in spatial order (the cooled gas has mixed the placement's
// order), with its clock reset to zero.
dem::SystemState generate(const GenerateSpec& spec);

}  // namespace fj::protocol
