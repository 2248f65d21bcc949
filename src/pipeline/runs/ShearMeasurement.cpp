#include "pipeline/runs/ShearMeasurement.h"

namespace fj::pipeline {

ShearMeasurement shear_and_measure(
    const dem::SystemState& state, const protocol::ShearSpec& spec,
    const std::function<void(std::uint64_t step, std::uint64_t total)>& progress) {
  ShearMeasurement m;
  m.record = protocol::shear(state, spec, progress);
  const analysis::OscillatoryShear shear{spec.gamma0, spec.omega, 0.0};
  m.cycles = analysis::moduli_per_cycle(m.record.time, m.record.shear_stress, shear);
  m.loop = analysis::stress_strain_loop(m.record.time, m.record.shear_stress, shear,
                                        m.reported().cycle);
  return m;
}

}  // namespace fj::pipeline
