#pragma once
// How a stage's params become its relaxation (dem/Relaxation.h, docs/rest.md): the method
// (relax.method), the rule (relax.rule) and their keys, read in one place for generate, compress
// and check_rest. Each function reads exactly the keys that the stage's key holds under those
// choices (pipeline/cli/StageKeys.h). The combinations the engine cannot run (FIRE under the cold
// rule) were refused where the params were loaded (params/PipelineRules.cpp).

#include <string>
#include <vector>

#include "dem/Relaxation.h"
#include "params/Params.h"

namespace fj::pipeline {

// The compression's relaxation: the cold rule (T_th, t_relax_min) or the rule of rest (with its
// force_tol, P_floor, t_check), by the dynamics or by FIRE (fire_dt_max). The verification
// window and the schedule are compress's own (stages/compress.cpp).
dem::RelaxSettings compress_relax_settings(const params::Params& p);

// generate's: the dynamics to T < T_th (the rule is not read: a gas has no network to test), or
// FIRE to rest under the rule of rest's tolerances (a random placement far below phi_c ends
// unjammed, P < P_floor).
dem::RelaxSettings generate_relax_settings(const params::Params& p);

// check_rest's window: the method alone (relax.method, and relax.fire_dt_max under fire); a
// fixed window tests no rule.
dem::RelaxSettings window_relax_settings(const params::Params& p);

bool fire_method(const params::Params& p);  // relax.method = fire

// The keys the rule of rest reads (relax.rule, force_tol, P_floor, t_check) and FIRE's
// (relax.method, fire_dt_max): a stage's key holds them when it relaxes by them.
const std::vector<std::string>& rest_rule_keys();
const std::vector<std::string>& fire_method_keys();

}  // namespace fj::pipeline
