#include "pipeline/runs/StateMeasurement.h"

#include "dem/Observables.h"

namespace fj::pipeline {

StateMeasurement measure_state(const dem::SystemState& s, const dem::ContactLaw& law,
                               const dem::IntegratorSettings& integrator) {
  dem::Simulation probe(s, law, dem::ShearProtocol{}, integrator);
  StateMeasurement m;
  m.pressure = dem::stress(probe.measure(), s.box.L).pressure();
  m.state = probe.state();
  const dem::Coordination z = dem::coordination(m.state, law.frictional());
  m.z = z.without_rattlers;
  m.z_raw = z.raw;
  return m;
}

}  // namespace fj::pipeline
