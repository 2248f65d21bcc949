#include "pipeline/cli/ScalingFitSettings.h"

namespace fj::pipeline {

const std::vector<std::string>& scaling_fit_param_keys() {
  static const std::vector<std::string> keys = {"fit.plateau_rtol", "fit.max_frictionless_ratio"};
  return keys;
}

analysis::ScalingFitOptions scaling_fit_options(const params::Params& p) {
  analysis::ScalingFitOptions o;
  o.second_plateau.plateau_rtol = p.real("fit.plateau_rtol");
  o.second_plateau.max_frictionless_ratio = p.real("fit.max_frictionless_ratio");
  return o;
}

}  // namespace fj::pipeline
