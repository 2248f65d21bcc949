// fig4: G/G_lin against the scaling variable x, a series per (gamma0, mu), and the fit. The
// script gives each mu one colour and each gamma0 one symbol: every point carries the rank of its
// mu and of its gamma0, and the key's entries are the tables mu_key and gamma0_key (a series of
// one row each), so the key has one line per mu and one per gamma0, not one per pair.
#include <algorithm>

#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/cli/StageKeys.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using figures::same;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  const pipeline::ScalingOutput f =
      pipeline::scaling_output(figures::single(in, "scaling", "fit_scaling"));
  DataTable t("points", {"x", "G_over_G_lin", "used", "reason", "mu", "gamma0", "dphi", "phi", "sample",
                         "mu_index", "gamma0_index"},
              true);
  std::vector<std::pair<double, double>> pairs;  // (gamma0, mu), first appearance order
  for (const auto& p : f.rows) {
    const std::pair<double, double> key{p.gamma0, p.mu};
    if (std::none_of(pairs.begin(), pairs.end(), [&](const auto& q) {
          return same(q.first, key.first) && same(q.second, key.second);
        }))
      pairs.push_back(key);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<double> g0s, mus;
  for (const auto& [g0, mu] : pairs) g0s.push_back(g0), mus.push_back(mu);
  g0s = figures::distinct(g0s, false);
  mus = figures::distinct(mus, false);
  // 1-based, as gnuplot's linetypes
  auto rank = [](const std::vector<double>& v, double x) {
    return static_cast<double>(std::find_if(v.begin(), v.end(), [&](double y) { return same(x, y); }) -
                               v.begin() + 1);
  };
  for (const auto& [g0, mu] : pairs) {
    t.add_series("γ_0 = " + figures::key_number(g0) + ", " + figures::mu_title(mu));
    for (const auto& p : f.rows)
      if (same(p.gamma0, g0) && same(p.mu, mu))
        t.add_row({p.x, p.g_over_g_lin, p.used, static_cast<double>(static_cast<int>(p.reason)), mu,
                   g0, p.dphi, p.phi, p.sample, rank(mus, mu), rank(g0s, g0)});
  }
  DataTable mu_key("mu_key", {"mu", "mu_index"}, true);
  for (double mu : mus) {
    mu_key.add_series(figures::mu_title(mu));
    mu_key.add_row({mu, rank(mus, mu)});
  }
  DataTable g0_key("gamma0_key", {"gamma0", "gamma0_index"}, true);
  for (double g0 : g0s) {
    g0_key.add_series("γ_0 = " + figures::key_number(g0));
    g0_key.add_row({g0, rank(g0s, g0)});
  }
  return {t, mu_key, g0_key, figures::one_row("fit", {{"b1", f.b1.value}, {"b1_error", f.b1.error},
                                      {"b2", f.b2.value}, {"b2_error", f.b2.error},
                                      {"A0", f.a0.value}, {"A0_error", f.a0.error},
                                      {"A1", f.a1.value}, {"A1_error", f.a1.error},
                                      {"c", f.c.value},   {"c_error", f.c.error},
                                      {"converged", f.converged ? 1.0 : 0.0},
                                      {"used", f.used},   {"points", f.points}})};
}

// One fit_scaling over the shears at phi_c + dphi of every sample and mu (with the static G_lin,
// the samples' linear artifacts too).
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const bool static_g_lin = pipeline::static_g_lin(p);
  std::vector<std::string> shears, phic, linear;
  for (double mu : jobs.mus("figures.fig4.mu"))
    for (std::size_t s = 0; s < jobs.samples(); ++s) {
      phic.push_back(jobs.find_phic(mu, s, {}));
      if (static_g_lin) linear.push_back(jobs.linear(mu, s, {}));
      for (double dphi : p.reals("figures.fig4.dphi"))
        for (double g0 : p.reals("figures.fig4.gamma0")) shears.push_back(jobs.shear_at_dphi(mu, s, dphi, g0, {}));
    }
  f.add("scaling", jobs.fit_scaling(shears, phic, linear));
}

// The preset keys of Fig 4.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.fig4.mu", Kind::kRealList, above(0), {}, "[1.0e-3, 1.0e-2, 1.0e-1]", "Fig 4: friction values"},
      {"figures.fig4.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]", "Fig 4: amplitudes"},
      {"figures.fig4.dphi", Kind::kRealList, distance_to_jamming(), {}, "[1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 1.0e-2]",
       "Fig 4 (and S8): phi - phi_c values"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& fig4_product() {
  static const ProductSpec spec{
      .name = "fig4",
      .description = "G/G_lin against the scaling variable, and the scaling fit",
      .groups = {{"scaling", "fit_scaling",
                  "one fit_scaling over shears at phi_c + dphi of every sample"}},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
      .report_sections = {{"scaling", ReportSection::scaling}},
  };
  return spec;
}

}  // namespace fj::products
