// S7: Z0 against mu: mean over the samples, min, max, standard error; every sample's value.
#include "figures/TableRows.h"
#include "products/G0Fit.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

std::vector<figures::DataTable> tables(const figures::FigureInputs& in) {
  return figures::per_mu_summary(in, "Z0", [](const pipeline::PhicInput& p) { return p.z0; });
}

}  // namespace

const ProductSpec& s5_product();

// S5's find_phic (the same group, the same artifacts), and S5's plan for them.
const ProductSpec& s7_product() {
  static const ProductSpec spec{
      .name = "S7",
      .description = "Z0 against mu",
      .groups = {{"phic", "find_phic", "find_phic per mu of " + kSweepMu + " and sample"}},
      .tables = tables,
      .plan = s5_product().plan,
  };
  return spec;
}

}  // namespace fj::products
