// fig1: G and G'' against gamma0 at one phi, a series per mu (descending, the frictionless last);
// G_error is the shear's last-cycle change |G_n - G_n-1| of its per-cycle G (NaN with fewer than
// 3 cycles: report::last_cycle_change, the report's error of a shear's G).
#include "figures/TableRows.h"
#include "products/ProductSpec.h"
#include "report/Rows.h"

namespace fj::products {

namespace {

using figures::DataTable;
using pipeline::ShearInput;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("phi");
  const auto arts = in.group("shear", "shear");
  std::vector<ShearInput> s;
  std::vector<double> error_of;  // by position in s
  for (const auto* a : arts) {
    s.push_back(pipeline::shear_input(*a));
    error_of.push_back(report::last_cycle_change(pipeline::shear_cycle_g_or_none(*a)));
  }
  auto error = [&](const ShearInput& r) {
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s[k].key == r.key) return error_of[k];
    return figures::kNaN;
  };
  DataTable t("G", {"gamma0", "G", "G_error", "G_loss", "mu", "phi", "key"}, true);
  std::vector<double> mus;
  for (const auto& r : s) mus.push_back(r.mu);
  for (double mu : figures::distinct(mus, true)) {
    t.add_series(figures::mu_title(mu));
    const auto rows = figures::rows_where(
        s, [&](const auto& r) { return figures::same(r.mu, mu); }, &ShearInput::gamma0);
    for (const auto& r : rows) t.add_row({r.gamma0, r.g, error(r), r.g_loss, r.mu, r.phi, r.key});
  }
  return {t};
}

}  // namespace

const ProductSpec& fig1_product() {
  static const ProductSpec spec{
      .name = "fig1",
      .description = "G and G'' against gamma0 at one phi, per mu",
      .groups = {{"shear", "shear", "shears at a saved phi of the first sample, per mu and gamma0"}},
      .params = {"phi"},
      .tables = tables,
  };
  return spec;
}

}  // namespace fj::products
