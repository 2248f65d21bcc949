#include "protocol/RestCheck.h"

#include <cmath>

#include "dem/Observables.h"

namespace fj::protocol {

namespace {

RestCheckSide describe(const dem::SystemState& s, const dem::ContactLaw& law,
                       const linear::StaticOptions& solve) {
  RestCheckSide side;
  const linear::StaticResult r = linear::static_response(s, law, solve);
  side.status = r.response.status;
  side.g = r.response.g;
  side.rest = dem::measure_rest(s, law);
  side.z = dem::coordination(s, law.frictional()).without_rattlers;
  return side;
}

}  // namespace

double RestCheck::g_change() const {
  if (before.g == 0.0 && after.g == 0.0) return 0.0;
  return (after.g - before.g) / std::fabs(before.g);
}

bool RestCheck::kept(double rtol) const {
  return before.status == after.status && std::fabs(g_change()) <= rtol;
}

RestCheck check_rest(const dem::SystemState& state, const dem::ContactLaw& law,
                     const dem::IntegratorSettings& integrator, double time,
                     const linear::StaticOptions& solve) {
  RestCheck c;
  c.before = describe(state, law, solve);
  dem::Simulation sim(state, law, dem::ShearProtocol{}, integrator);
  sim.run(static_cast<std::uint64_t>(std::ceil(time / integrator.dt)));
  c.after = describe(sim.state(), law, solve);
  return c;
}

}  // namespace fj::protocol
