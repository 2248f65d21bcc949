#include "pipeline/cli/LinearSettings.h"

namespace fj::pipeline {

const std::vector<std::string>& linear_param_keys() {
  static const std::vector<std::string> keys = {"linear.max_residual"};
  return keys;
}

linear::StaticOptions static_options(const params::Params& p) {
  linear::StaticOptions o;
  o.max_residual = p.real("linear.max_residual");
  return o;
}

}  // namespace fj::pipeline
