#include "pipeline/cli/ShearSettings.h"

#include "pipeline/cli/ContactLawParams.h"
#include "pipeline/cli/StageCli.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fj::pipeline {

const std::vector<std::string>& shear_param_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"shear.omega", "shear.cycles", "shear.samples_per_cycle",
                                  "integrator.dt"};
    for (const std::string& law : contact_law_keys()) k.push_back(law);
    return k;
  }();
  return keys;
}

protocol::ShearSpec shear_spec(const params::Params& p, double mu, double gamma0, int threads) {
  protocol::ShearSpec spec;
  spec.law = contact_law(p, mu);
  spec.gamma0 = gamma0;
  spec.omega = p.real("shear.omega");
  spec.cycles = static_cast<int>(p.integer("shear.cycles"));
  StageOptions options;
  options.threads = threads;
  spec.integrator = integrator(p, options);
  // The whole steps between samples that give about samples_per_cycle.
  const double steps_per_cycle = 2.0 * std::numbers::pi / spec.omega / spec.integrator.dt;
  const double per_cycle = static_cast<double>(p.integer("shear.samples_per_cycle"));
  spec.sample_every =
      static_cast<std::uint64_t>(std::max(1.0, std::floor(steps_per_cycle / per_cycle)));
  return spec;
}

}  // namespace fj::pipeline
