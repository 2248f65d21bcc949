// S5: phi_c against mu: mean over the samples, min, max, standard error; every sample's value.
#include "figures/TableRows.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

std::vector<figures::DataTable> tables(const figures::FigureInputs& in) {
  return figures::per_mu_summary(in, "phi_c", [](const pipeline::PhicInput& p) { return p.phi_c; });
}

}  // namespace

const ProductSpec& s5_product() {
  static const ProductSpec spec{
      .name = "S5",
      .description = "phi_c against mu",
      .groups = {{"phic", "find_phic", "find_phic per mu of figures.fig5.mu and sample"}},
      .tables = tables,
  };
  return spec;
}

}  // namespace fj::products
