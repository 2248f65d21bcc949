#pragma once
// The compress protocol (SPEC §4): from a generated state, with friction mu on, repeat
//   phi_{n+1} = phi_I + (n+1) Delta phi;  L, r_i scaled by sqrt(phi_n / phi_{n+1});  relax
// (at least t_relax_min, then until T < T_th), and hand over the relaxed state at every phi of
// the save grid.

#include <functional>
#include <vector>

#include "dem/Protocols.h"
#include "dem/Simulation.h"

namespace fj::protocol {

struct CompressSpec {
  dem::ContactLaw law;          // mu > 0: frictional packings, one history per mu
  double delta_phi = 1e-4;
  std::vector<double> save;     // packing fractions to hand over, on the grid phi_I + k Delta phi
  dem::IntegratorSettings integrator;
  dem::RelaxSettings relax;
};

// Calls `saved(phi, state)` for every phi of spec.save, in increasing order. The grid is
// phi_I + k Delta phi with phi_I the packing fraction of `start`; a save phi off the grid by
// more than 1e-9 is an error, reported before any work is done.
void compress(const dem::SystemState& start, const CompressSpec& spec,
              const std::function<void(double phi, const dem::SystemState& state)>& saved,
              const std::function<void(double phi)>& progress = {});

// The grid steps k (phi = phi_I + k Delta phi) of the save list, validated.
std::vector<long> grid_steps(double phi_initial, double delta_phi, const std::vector<double>& save);

}  // namespace fj::protocol
