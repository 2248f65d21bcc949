// S8: G_lin - G0 against phi - phi_c, a series per listed mu; the exponent a per mu (inset).
#include <algorithm>

#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/cli/InputError.h"
#include "products/G0Fit.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using figures::Row;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  const store::Artifact& a = figures::single(in, "g0", "fit_g0_dz");
  const std::vector<double> mus = in.manifest().param_list("mu");
  if (mus.empty())
    throw pipeline::InputError(in.manifest_name() + ": product S8 needs the param list 'mu'");
  const pipeline::G0Output g = pipeline::g0_output(a);
  const pipeline::GLinTable gl = pipeline::g_lin_table_of(a);
  DataTable t("dG", {"dphi", "dG", "G_lin", "G0", "used", "mu", "phi", "sample"}, true);
  for (double mu : mus) {
    t.add_series(figures::mu_title(mu));
    double g0 = figures::kNaN;
    for (const auto& r : g.per_mu)
      if (figures::same(r.mu, mu) && r.converged == 1.0) g0 = r.g0;
    std::vector<const pipeline::GLinRow*> rows;
    for (const auto& r : gl.rows)
      if (figures::same(r.mu, mu)) rows.push_back(&r);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto* x, const auto* y) { return x->dphi < y->dphi; });
    for (const auto* r : rows)
      t.add_row({r->dphi, r->g_lin - g0, r->g_lin, g0, r->used, mu, r->phi, r->sample});
  }
  return {t, figures::per_mu_rows("a", g, {"mu", "a", "a_error", "converged"},
                                  [](const auto& r) -> Row {
                                    return {r.mu, r.a, r.a_error, r.converged};
                                  })};
}

// Fig 5's fit, with the series of kS8Mu.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  for (double mu : jobs.params().reals(kS8Mu)) f.param("mu", mu);
  f.add("g0", g0_fit(jobs));
}

// The preset keys of Fig S8.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {kS8Mu, Kind::kRealList, above(0), {}, "[0.01, 0.05, 0.1, 0.5, 1.0]", "Fig S8: friction values"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& s8_product() {
  static const ProductSpec spec{
      .name = "S8",
      .description = "G_lin - G0 against phi - phi_c per listed mu, and the exponent a",
      .groups = {{"g0", "fit_g0_dz", "Fig 5's fit_g0_dz (G0Fit.h)"}},
      .params = {"mu"},  // repeated: the series
      .keys = keys(),
      .tables = tables,
      .plan = plan,
  };
  return spec;
}

}  // namespace fj::products
