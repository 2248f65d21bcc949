// fig5: G0 against mu (every per_mu row; the script plots the converged ones).
#include "figures/TableRows.h"
#include "products/G0Fit.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using figures::Row;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  const pipeline::G0Output g = pipeline::g0_output(figures::single(in, "g0", "fit_g0_dz"));
  return {figures::per_mu_rows("G0", g, {"mu", "G0", "G0_error", "converged", "states"},
                               [](const auto& r) -> Row {
                                 return {r.mu, r.g0, r.g0_error, r.converged, r.states};
                               })};
}

void plan(JobPlanner& jobs, ManifestWriter& f) { f.add("g0", g0_fit(jobs)); }

}  // namespace

const ProductSpec& fig5_product() {
  static const ProductSpec spec{
      .name = "fig5",
      .description = "G0 against mu",
      .groups = {{"g0", "fit_g0_dz", "one fit_g0_dz over every sample of figures.fig5.mu"}},
      .tables = tables,
      .plan = plan,
      .report_sections = {{"g0", ReportSection::g0}},
  };
  return spec;
}

}  // namespace fj::products
