#include "protocol/Generate.h"

#include "dem/RandomPlacement.h"

#include "dem/SpatialOrder.h"

namespace fj::protocol {

dem::SystemState generate(const GenerateSpec& spec) {
  dem::ContactLaw law;  // mu = 0
  law.kn = spec.kn;
  law.eta_n = spec.eta_n;
  dem::Simulation sim(dem::random_placement(spec.n, spec.phi_initial, spec.seed), law,
                      dem::ShearProtocol{}, spec.integrator);
  dem::relax(sim, spec.relax);
  dem::SystemState s = dem::sorted_by_cells(sim.state());
  s.time_origin = 0.0;
  s.step = 0;
  return s;
}

}  // namespace fj::protocol
