#pragma once
// The static solve a stage builds from the params (SPEC §7: the frictional stiffness matrix),
// beside the keys linear's key holds (pipeline/cli/StageKeys.h). linear and check_rest read it.

#include <string>
#include <vector>

#include "linear/StaticResponse.h"
#include "params/Params.h"

namespace fj::pipeline {

// The params a static solve reads.
const std::vector<std::string>& linear_param_keys();

linear::StaticOptions static_options(const params::Params& p);

}  // namespace fj::pipeline
