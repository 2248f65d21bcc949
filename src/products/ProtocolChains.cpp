#include "products/ProtocolChains.h"

#include <algorithm>

#include "analysis/Format.h"
#include "pipeline/cli/RelaxSettings.h"
#include "products/G0Fit.h"

namespace fj::products {

using analysis::fmt_g;

std::size_t samples_at_other_n(const JobPlanner& jobs) {
  const std::int64_t n = jobs.params().integer("finite_size.samples");
  return n == 0 ? jobs.samples() : std::min<std::size_t>(jobs.samples(), static_cast<std::size_t>(n));
}

ProtocolChains protocol_chains(JobPlanner& jobs) {
  const params::Params& p = jobs.params();
  ProtocolChains out;
  out.mus = jobs.mus("report.t_relax_mu");
  const std::vector<double> sweep = jobs.mus(kSweepMu);
  for (double mu : out.mus)
    if (std::find(sweep.begin(), sweep.end(), mu) == sweep.end())
      throw jobs.error("report.t_relax_mu", "mu = " + fmt_g(mu) +
                                                " is not in " + kSweepMu + ", whose phi_c(mu) the "
                                                "protocol table compares");
  if (out.mus.empty()) out.mus = sweep;
  if (const std::int64_t n = p.integer("report.t_relax_N"); n != 0 && n != jobs.disks()) {
    const auto sizes = p.integers("finite_size.N");
    if (std::find(sizes.begin(), sizes.end(), n) == sizes.end())
      throw jobs.error("report.t_relax_N", "N = " + std::to_string(n) +
                                               " is not in finite_size.N, whose chain would be "
                                               "the preset's own row");
    out.disks = n;
  }
  out.samples = out.disks ? samples_at_other_n(jobs) : jobs.samples();
  // The cold rule's t_relax_min (the old protocol, beside a preset of the rule of rest), and
  // the rule of rest at other tolerances. Beside a FIRE preset the other rules relax by the
  // dynamics, and say so.
  const bool rest_preset = p.text("relax.rule") == "rest";
  const bool fire_preset = pipeline::fire_method(p);
  if (out.disks) out.chains.push_back({{}, out.disks, {}});
  for (double t : p.reals("report.t_relax_min")) {
    std::optional<Rule> cold;
    if (rest_preset) cold = Rule{false, 0.0, 0.0, false, fire_preset};
    out.chains.push_back({t, out.disks, cold});
  }
  // Paired lists: the rule of rest at other (force_tol, P_floor), by the dynamics and by FIRE.
  const auto pairs = [&](const std::string& tol_key, const std::string& floor_key) {
    const std::vector<double> tols = p.reals(tol_key), floors = p.reals(floor_key);
    if (tols.size() != floors.size())
      throw params::ParamError(p.origin(floor_key) + ": " + floor_key + " must have one value per " +
                               tol_key + " (" + std::to_string(tols.size()) + "), not " +
                               std::to_string(floors.size()));
    std::vector<std::pair<double, double>> list;
    for (std::size_t k = 0; k < tols.size(); ++k) list.emplace_back(tols[k], floors[k]);
    return list;
  };
  for (const auto& [tol, p_floor] : pairs("report.rest_force_tol", "report.rest_P_floor"))
    out.chains.push_back({{}, out.disks, Rule{true, tol, p_floor, false, fire_preset}});
  for (const auto& [tol, p_floor] : pairs("report.fire_force_tol", "report.fire_P_floor"))
    out.chains.push_back({{}, out.disks, Rule{true, tol, p_floor, true, false}});
  return out;
}

}  // namespace fj::products
