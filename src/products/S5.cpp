// S5: phi_c against mu: mean over the samples, min, max, standard error; every sample's value.
#include "figures/TableRows.h"
#include "products/G0Fit.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

std::vector<figures::DataTable> tables(const figures::FigureInputs& in) {
  return figures::per_mu_summary(in, "phi_c", [](const pipeline::PhicInput& p) { return p.phi_c; });
}

// The find_phic of every sample of the sweep's mu (kSweepMu).
void plan(JobPlanner& jobs, ManifestWriter& f) {
  for (double mu : jobs.mus(kSweepMu))
    for (std::size_t s = 0; s < jobs.samples(); ++s) f.add("phic", jobs.find_phic(mu, s, {}));
}

}  // namespace

const ProductSpec& s5_product() {
  static const ProductSpec spec{
      .name = "S5",
      .description = "phi_c against mu",
      .groups = {{"phic", "find_phic", "find_phic per mu of " + kSweepMu + " and sample"}},
      .tables = tables,
      .plan = plan,
      .report_sections = {{"phic", ReportSection::mu_phic}},
  };
  return spec;
}

}  // namespace fj::products
