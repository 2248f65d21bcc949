#pragma once
// The gas a stage builds from the params (SPEC §4): N disks placed at random at phi_I and
// relaxed (the dynamics to T < T_th, or FIRE to rest: docs/rest.md), beside the list of the
// params keys that determine it (what generate's key holds, pipeline/cli/StageKeys.h).

#include <cstdint>
#include <string>
#include <vector>

#include "dem/Simulation.h"
#include "params/Params.h"
#include "protocol/Generate.h"

namespace fj::pipeline {

// The params a gas reads: FIRE and the rule of rest it stops on only when chosen, so that every
// gas of the dynamics keeps its key (docs/rest.md, "Relaxation by FIRE").
std::vector<std::string> generate_param_keys(const params::Params& p);

// The spec of the gas of placement seed `seed`, with its relaxation's progress on stderr.
protocol::GenerateSpec generate_spec(const params::Params& p, std::int64_t seed,
                                     const dem::IntegratorSettings& integrator);

}  // namespace fj::pipeline
