#pragma once
// The scaling fit fit_scaling runs from the params (SPEC §4; analysis/ScalingFit.h): its rule of
// the second plateau, beside the keys it puts in fit_scaling's key (pipeline/cli/StageKeys.h,
// which adds G_lin's own keys).

#include <string>
#include <vector>

#include "analysis/ScalingFit.h"
#include "params/Params.h"

namespace fj::pipeline {

const std::vector<std::string>& scaling_fit_param_keys();

analysis::ScalingFitOptions scaling_fit_options(const params::Params& p);

}  // namespace fj::pipeline
