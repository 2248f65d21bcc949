#include "products/G0Fit.h"

#include <algorithm>

#include "pipeline/cli/StageKeys.h"

namespace fj::products {

std::vector<double> g0_fit_mus(JobPlanner& jobs) {
  std::vector<double> mus = jobs.mus(kSweepMu);
  for (double mu : jobs.mus(kS8Mu))
    if (std::find(mus.begin(), mus.end(), mu) == mus.end()) mus.push_back(mu);
  return mus;
}

std::string g0_fit(JobPlanner& jobs) {
  const params::Params& p = jobs.params();
  const bool static_g_lin = pipeline::static_g_lin(p);
  std::vector<std::string> shears, phic, linear;
  for (double mu : g0_fit_mus(jobs))
    for (std::size_t s = 0; s < jobs.samples(); ++s) {
      phic.push_back(jobs.find_phic(mu, s, {}));
      if (static_g_lin) {
        linear.push_back(jobs.linear(mu, s, {}));
        continue;
      }
      for (double dphi : p.reals(kSweepDphi))
        for (double g0 : p.reals(kSweepGamma0)) shears.push_back(jobs.shear_at_dphi(mu, s, dphi, g0, {}));
    }
  return jobs.fit_g0_dz(shears, phic, linear, {});
}

}  // namespace fj::products
