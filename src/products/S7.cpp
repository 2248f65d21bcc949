// S7: Z0 against mu: mean over the samples, min, max, standard error; every sample's value.
#include "figures/TableRows.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

std::vector<figures::DataTable> tables(const figures::FigureInputs& in) {
  return figures::per_mu_summary(in, "Z0", [](const pipeline::PhicInput& p) { return p.z0; });
}

// The find_phic of every sample of figures.fig5.mu.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  for (double mu : jobs.mus("figures.fig5.mu"))
    for (std::size_t s = 0; s < jobs.samples(); ++s) f.add("phic", jobs.find_phic(mu, s, {}));
}

}  // namespace

const ProductSpec& s7_product() {
  static const ProductSpec spec{
      .name = "S7",
      .description = "Z0 against mu",
      .groups = {{"phic", "find_phic", "find_phic per mu of figures.fig5.mu and sample"}},
      .tables = tables,
      .plan = plan,
  };
  return spec;
}

}  // namespace fj::products
