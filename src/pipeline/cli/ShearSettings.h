#pragma once
// The shear run a stage builds from the params (SPEC §4): the contact law (model.*), omega,
// cycles, the stress sampling interval and the integrator. The shear stage and find_phic (which
// runs shears in process) both build theirs here, so that find_phic's G(phi) are those the shear
// stage computes for the same params.

#include <string>
#include <vector>

#include "params/Params.h"
#include "protocol/ShearRun.h"

namespace fj::pipeline {

// The params keys that determine a shear's result (what a stage running shears puts in its key).
const std::vector<std::string>& shear_param_keys();

// The spec for friction `mu` and amplitude `gamma0`; `threads` as in IntegratorSettings.
protocol::ShearSpec shear_spec(const params::Params& p, double mu, double gamma0, int threads);

}  // namespace fj::pipeline
