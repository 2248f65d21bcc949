// fig2: stress-strain loops at one (phi, gamma0), a series per mu.
#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using pipeline::ShearInput;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("phi");
  in.param("gamma0");
  const auto arts = in.group("shear", "shear");
  DataTable t("loop", {"strain", "stress_change", "gamma0", "mu"}, true);
  std::vector<ShearInput> s;
  for (const auto* a : arts) s.push_back(pipeline::shear_input(*a));
  std::vector<double> mus;
  for (const auto& r : s) mus.push_back(r.mu);
  for (double mu : figures::distinct(mus, true)) {
    t.add_series(figures::mu_title(mu));
    for (std::size_t k = 0; k < s.size(); ++k)
      if (figures::same(s[k].mu, mu)) figures::add_loop_rows(t, *arts[k], s[k]);
  }
  return {t};
}

// Shears at one saved phi and one gamma0 of the first sample, per mu.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const double phi = p.real("figures.fig2.phi"), g0 = p.real("figures.fig2.gamma0");
  jobs.require_saved_phi(phi, "figures.fig2.phi");
  f.param("phi", phi);
  f.param("gamma0", g0);
  for (double mu : jobs.mus("figures.fig2.mu")) f.add("shear", jobs.shear_at_phi(mu, 0, phi, g0, {}));
}

// The preset keys of Fig 2.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.fig2.phi", Kind::kReal, packing_fraction(), {}, "0.87", "Fig 2: loops at this phi"},
      {"figures.fig2.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-6", "Fig 2: amplitude"},
      {"figures.fig2.mu", Kind::kRealList, at_least(0), {}, "[1.0e-4, 1.0e-5, 1.0e-6, 0.0]", "Fig 2: friction values"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& fig2_product() {
  static const ProductSpec spec{
      .name = "fig2",
      .description = "stress-strain loops at one phi and gamma0, per mu",
      .groups = {{"shear", "shear", "shears at a saved phi of the first sample, one gamma0, per mu"}},
      .params = {"phi", "gamma0"},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
      .report_sections = {{"shear", ReportSection::loop_shears}},
  };
  return spec;
}

}  // namespace fj::products
