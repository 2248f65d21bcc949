// The report (stages/report.cpp, src/report/): every figure's inputs, and its own groups.
#include "products/ProductSpec.h"

namespace fj::products {

const ProductSpec& report_product() {
  static const ProductSpec spec{
      .name = "report",
      .kind = ProductKind::report,
      .description = "the paper's claims beside ours, with verdicts (report.md)",
      .groups = {{"trelax.phic", "find_phic",
                  "find_phic after compressions of other relaxation times and rules "
                  "(report.t_relax_min, report.rest_force_tol and report.rest_P_floor, "
                  "report.fire_force_tol and report.fire_P_floor)"},
                 {"static.linear", "linear",
                  "the static response of every compression the figures use (G_static)"}},
      .carries_figures = true,
      .read_by_sections = {"fig1.shear", "fig2.shear", "fig3.shear", "fig3.phic", "fig4.scaling",
                           "fig5.g0", "S1.shear", "S1.phic", "S5.phic", "trelax.phic",
                           "static.linear", "finite_size.N<n>.phic", "finite_size.N<n>.g0"},
  };
  return spec;
}

}  // namespace fj::products
