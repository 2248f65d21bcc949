#pragma once
// How find_phic looks for phi_c from the params (SPEC §4, §7): by the stiffness matrix
// (find_phic.method = static) or by shears at find_phic.gamma0, and the threshold G_th, beside
// the keys find_phic's key holds (pipeline/cli/StageKeys.h).

#include <string>
#include <vector>

#include "params/Params.h"

namespace fj::pipeline {

struct JammingSearch {
  bool by_static = false;  // G_static of the linear artifact, no shear
  double gamma0 = 0.0;     // the shears' amplitude (0 when static: not read)
  double g_threshold = 0.0;
};

// The params find_phic reads: the method and G_th, and under the dynamic method gamma0 and
// every key of its shears (ShearSettings.h).
std::vector<std::string> find_phic_param_keys(const params::Params& p);

JammingSearch jamming_search(const params::Params& p);

}  // namespace fj::pipeline
