#include "pipeline/cli/CompressSettings.h"

#include <algorithm>
#include <cmath>

#include "pipeline/cli/ContactLawParams.h"
#include "pipeline/cli/RelaxSettings.h"
#include "pipeline/cli/StageCli.h"

namespace fj::pipeline {

std::vector<std::string> compress_param_keys(const params::Params& p) {
  std::vector<std::string> keys = {"compress.delta_phi", "compress.phi_max", "compress.save_coarse",
                                   "compress.save_fine", "relax.T_th", "relax.t_relax_min",
                                   "integrator.dt"};
  for (const std::string& k : contact_law_keys()) keys.push_back(k);
  // The rule of rest and its schedule join the key only when chosen, so that every compression
  // of the cold rule keeps the key it had (docs/rest.md).
  if (p.text("relax.rule") == "rest") {
    keys.insert(keys.end(), rest_rule_keys().begin(), rest_rule_keys().end());
    keys.insert(keys.end(), {"relax.t_verify", "relax.verify_rtol", "compress.coarse_delta_phi"});
  }
  // fine_above shapes only a coarse schedule: without one it is not read, and not keyed.
  if (coarse_schedule(p)) keys.push_back("compress.fine_above");
  if (fire_method(p)) keys.insert(keys.end(), fire_method_keys().begin(), fire_method_keys().end());
  return keys;
}

protocol::CompressSpec compress_spec(const params::Params& p, double mu, std::vector<double> save,
                                     const dem::IntegratorSettings& integrator) {
  protocol::CompressSpec spec;
  spec.law = contact_law(p, mu);
  spec.delta_phi = p.real("compress.delta_phi");
  spec.save = std::move(save);
  spec.integrator = integrator;
  spec.relax = compress_relax_settings(p);  // the method and the rule, docs/rest.md
  if (p.text("relax.rule") == "rest") {
    spec.verify_time = p.real("relax.t_verify");
    spec.verify_rtol = p.real("relax.verify_rtol");
    spec.coarse_delta_phi = p.real("compress.coarse_delta_phi");
    if (coarse_schedule(p)) spec.fine_above = p.real("compress.fine_above");
  }
  // The schedule's rules between keys (a multiple of delta_phi, the rule of rest) were checked
  // where the params were loaded (params/PipelineRules.cpp), with where each value came from.
  return spec;
}

bool coarse_schedule(const params::Params& p) {
  return p.text("relax.rule") == "rest" && p.real("compress.coarse_delta_phi") > 0.0;
}

std::vector<double> save_grid(double phi_i, const params::Params& p) {
  const double dphi = p.real("compress.delta_phi"), phi_max = p.real("compress.phi_max");
  const auto& fine = p.reals("compress.save_fine");
  if (fine.size() != 2 || !(fine[0] <= fine[1]))
    throw params::ParamError("compress.save_fine must be [lo, hi] with lo <= hi");
  if (!(phi_max > phi_i)) throw params::ParamError("compress.phi_max must exceed generate.phi_I");
  const long last = std::lround((phi_max - phi_i) / dphi);
  const long coarse = std::max(1L, std::lround(p.real("compress.save_coarse") / dphi));
  std::vector<double> grid;
  for (long k = 0; k <= last; ++k) {
    const double phi = phi_i + static_cast<double>(k) * dphi;
    if (k % coarse == 0 || k == last || (phi >= fine[0] - 1e-12 && phi <= fine[1] + 1e-12))
      grid.push_back(phi);
  }
  return grid;
}

}  // namespace fj::pipeline
