#pragma once
// Does a saved state stay what it is? (docs/rest.md, "Checking a compression")
// The state is relaxed `time` more under the damped dynamics of its own law, and its class
// (rigid, unjammed, flowing: the static response of SPEC §7), G_static, static pressure and
// force ratio are compared before and after. A state at rest keeps its class and its G_static.

#include "dem/ContactLaw.h"
#include "dem/Rest.h"
#include "dem/Simulation.h"
#include "dem/SystemState.h"
#include "linear/StaticResponse.h"

namespace fj::protocol {

struct RestCheckSide {
  linear::ResponseStatus status = linear::ResponseStatus::kUnjammed;
  double g = 0.0;  // G_static, sliding contacts as sliding
  dem::RestMeasure rest;
  double z = 0.0;  // rattlers removed
};

struct RestCheck {
  RestCheckSide before, after;
  // Same class and |G_after - G_before| <= rtol |G_before| (G = 0 on both sides when unjammed).
  bool kept(double rtol) const;
  double g_change() const;  // (G_after - G_before) / |G_before|; 0 when both are 0
};

RestCheck check_rest(const dem::SystemState& state, const dem::ContactLaw& law,
                     const dem::IntegratorSettings& integrator, double time,
                     const linear::StaticOptions& solve = {});

}  // namespace fj::protocol
