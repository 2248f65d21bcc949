// S6: G0 against Z0 - Z_iso, and fit_g0_dz's line G0 = c + s (Z0 - Z_iso), the one the report
// judges.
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
  return {figures::per_mu_rows("G0", g, {"dZ", "G0", "G0_error", "mu", "in_line", "converged"},
                               [](const auto& r) -> Row {
                                 return {r.dz, r.g0, r.g0_error, r.mu, r.in_line, r.converged};
                               }),
          figures::one_row("line", {{"slope", g.line.slope},
                                    {"slope_error", g.line.slope_error},
                                    {"intercept", g.line.intercept},
                                    {"intercept_error", g.line.intercept_error},
                                    {"r_squared", g.line.r_squared},
                                    {"n", static_cast<double>(g.line.n)}})};
}

void plan(JobPlanner& jobs, ManifestWriter& f) { f.add("g0", g0_fit(jobs)); }

}  // namespace

const ProductSpec& s6_product() {
  static const ProductSpec spec{
      .name = "S6",
      .description = "G0 against Z0 - 3, and the line G0 = c + s (Z0 - 3) the report judges",
      .groups = {{"g0", "fit_g0_dz", "Fig 5's fit_g0_dz (G0Fit.h)"}},
      .tables = tables,
      .plan = plan,
  };
  return spec;
}

}  // namespace fj::products
