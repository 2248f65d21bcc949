#include "pipeline/cli/GenerateSettings.h"

#include <cstdio>

#include "pipeline/cli/RelaxSettings.h"

namespace fj::pipeline {

std::vector<std::string> generate_param_keys(const params::Params& p) {
  std::vector<std::string> keys = {"generate.N", "generate.phi_I", "relax.T_th", "integrator.dt",
                                   "model.kn", "model.eta_n"};
  if (fire_method(p)) {
    keys.insert(keys.end(), fire_method_keys().begin(), fire_method_keys().end());
    keys.insert(keys.end(), rest_rule_keys().begin(), rest_rule_keys().end());
  }
  return keys;
}

protocol::GenerateSpec generate_spec(const params::Params& p, std::int64_t seed,
                                     const dem::IntegratorSettings& integrator) {
  protocol::GenerateSpec spec;
  spec.n = static_cast<std::size_t>(p.integer("generate.N"));
  spec.phi_initial = p.real("generate.phi_I");
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.kn = p.real("model.kn");  // the law the key records
  spec.eta_n = p.real("model.eta_n");
  spec.integrator = integrator;
  spec.relax = generate_relax_settings(p);  // dynamics, or FIRE: docs/rest.md
  spec.relax.report_every = 100000;
  const char* measure = fire_method(p) ? "force ratio" : "T";
  spec.relax.progress = [measure](std::uint64_t step, double value) {
    std::fprintf(stderr, "[generate] step %llu, %s = %.3e\n", static_cast<unsigned long long>(step),
                 measure, value);
  };
  return spec;
}

}  // namespace fj::pipeline
