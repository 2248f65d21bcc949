// fig2: stress-strain loops at one (phi, gamma0), a series per mu.
#include "figures/TableRows.h"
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

}  // namespace

const ProductSpec& fig2_product() {
  static const ProductSpec spec{
      .name = "fig2",
      .description = "stress-strain loops at one phi and gamma0, per mu",
      .groups = {{"shear", "shear", "shears at a saved phi of the first sample, one gamma0, per mu"}},
      .params = {"phi", "gamma0"},
      .tables = tables,
  };
  return spec;
}

}  // namespace fj::products
