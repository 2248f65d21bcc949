// fig3: G against phi at one mu, a series per gamma0 (ascending), and phi_c.
#include "figures/TableRows.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using pipeline::ShearInput;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("mu");
  const auto s = figures::shears(in, "shear");
  const auto phic = figures::phics(in, "phic", true);
  DataTable t("G", {"phi", "G", "G_loss", "gamma0", "mu", "key"}, true);
  std::vector<double> g0s;
  for (const auto& r : s) g0s.push_back(r.gamma0);
  for (double g0 : figures::distinct(g0s, false)) {
    t.add_series("γ_0 = " + figures::key_number(g0));
    const auto rows = figures::rows_where(
        s, [&](const auto& r) { return figures::same(r.gamma0, g0); }, &ShearInput::phi);
    for (const auto& r : rows) t.add_row({r.phi, r.g, r.g_loss, r.gamma0, r.mu, r.key});
  }
  return {t, figures::phic_rows(phic)};
}

}  // namespace

const ProductSpec& fig3_product() {
  static const ProductSpec spec{
      .name = "fig3",
      .description = "G against phi at one mu, per gamma0, with phi_c",
      .groups = {{"shear", "shear", "shears over figures.fig3.phi and phi_c + figures.fig3.dphi of the first sample, per gamma0"},
                 {"phic", "find_phic", "the first sample's find_phic"}},
      .params = {"mu"},
      .tables = tables,
  };
  return spec;
}

}  // namespace fj::products
