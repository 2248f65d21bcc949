// fig1: G and G'' against gamma0 at one phi, a series per mu (descending, the frictionless last);
// G_error is the shear's last-cycle change |G_n - G_n-1| of its per-cycle G (NaN with fewer than
// 3 cycles: report::last_cycle_change, the report's error of a shear's G).
#include <map>

#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"
#include "report/Rows.h"

namespace fj::products {

namespace {

using figures::DataTable;
using pipeline::ShearInput;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("phi");
  const auto s = figures::shears(in, "shear");
  const auto cycles = figures::shear_cycles(in, "shear");
  std::map<std::string, double> error;  // by shear key
  for (std::size_t k = 0; k < s.size(); ++k) error[s[k].key] = report::last_cycle_change(cycles[k]);
  DataTable t("G", {"gamma0", "G", "G_error", "G_loss", "mu", "phi", "key"}, true);
  std::vector<double> mus;
  for (const auto& r : s) mus.push_back(r.mu);
  for (double mu : figures::distinct(mus, true)) {
    t.add_series(figures::mu_title(mu));
    const auto rows = figures::rows_where(
        s, [&](const auto& r) { return figures::same(r.mu, mu); }, &ShearInput::gamma0);
    for (const auto& r : rows) t.add_row({r.gamma0, r.g, error.at(r.key), r.g_loss, r.mu, r.phi, r.key});
  }
  return {t};
}

// Shears at one saved phi of the first sample, per mu and gamma0.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const double phi = p.real("figures.fig1.phi");
  jobs.require_saved_phi(phi, "figures.fig1.phi");
  f.param("phi", phi);
  for (double mu : jobs.mus("figures.fig1.mu"))
    for (double g0 : p.reals("figures.fig1.gamma0")) f.add("shear", jobs.shear_at_phi(mu, 0, phi, g0, {}));
}

// The preset keys of Fig 1.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.fig1.phi", Kind::kReal, packing_fraction(), {}, "0.87", "Fig 1: G vs gamma0 at this phi"},
      {"figures.fig1.mu", Kind::kRealList, at_least(0), {}, "[1.0e-2, 1.0e-3, 1.0e-4, 1.0e-5, 0.0]", "Fig 1: friction values"},
      {"figures.fig1.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-8, 3.0e-8, 1.0e-7, 3.0e-7, 1.0e-6, 3.0e-6, 1.0e-5, 3.0e-5, 1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2]", "Fig 1: amplitudes"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& fig1_product() {
  static const ProductSpec spec{
      .name = "fig1",
      .description = "G and G'' against gamma0 at one phi, per mu",
      .groups = {{"shear", "shear", "shears at a saved phi of the first sample, per mu and gamma0"}},
      .params = {"phi"},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
      .report_sections = {{"shear", ReportSection::linear_regime_shears}},
      .report_params = {{"phi", ReportParam::linear_regime_phi}},
  };
  return spec;
}

}  // namespace fj::products
