// fig5: G0 against mu (every per_mu row; the script plots the converged ones).
#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "pipeline/cli/StageKeys.h"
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

// The preset keys of Fig 5 (read by Figs S5-S8 and the finite-size table too).
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {kSweepMu, Kind::kRealList, above(0), {}, "[0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]",
       "Figs 5, S5, S6, S7: friction values"},
      {kSweepDphi, Kind::kRealList, distance_to_jamming(), {}, "[1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 1.0e-2]",
       "Figs 5, S6, S8: phi - phi_c of the states whose G_lin enters G_lin = G0 + A dphi^a"},
      {kSweepGamma0, Kind::kRealList, strain_amplitude(), {}, "[1.0e-7, 2.0e-7, 5.0e-7]",
       "Figs 5, S6, S8: amplitudes sheared at each state to extrapolate G_lin (>= fit.gamma0_min)"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& fig5_product() {
  static const ProductSpec spec{
      .name = "fig5",
      .description = "G0 against mu",
      .groups = {{"g0", "fit_g0_dz", "one fit_g0_dz over every sample of figures.fig5.mu"}},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
      .report_sections = {{"g0", ReportSection::g0}},
  };
  return spec;
}

}  // namespace fj::products
