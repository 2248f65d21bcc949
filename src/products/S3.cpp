// S3: loops at one (mu, phi), a series per gamma0 (descending), and the frictionless loop(s).
#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using pipeline::ShearInput;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("mu");
  in.param("phi");
  const auto arts = in.group("shear", "shear");
  const auto fl = in.group("frictionless", "shear", false);
  auto loops = [&](const std::string& name, const std::vector<const store::Artifact*>& g,
                   const std::string& prefix) {
    DataTable t(name, {"strain", "stress_change", "gamma0", "mu"}, true);
    std::vector<ShearInput> s;
    for (const auto* a : g) s.push_back(pipeline::shear_input(*a));
    std::vector<double> g0s;
    for (const auto& r : s) g0s.push_back(r.gamma0);
    for (double g0 : figures::distinct(g0s, true)) {
      t.add_series(prefix + "γ_0 = " + figures::key_number(g0));
      for (std::size_t k = 0; k < s.size(); ++k)
        if (figures::same(s[k].gamma0, g0)) figures::add_loop_rows(t, *g[k], s[k]);
    }
    if (t.series().empty()) t.add_series(prefix + "none");
    return t;
  };
  return {loops("loop", arts, ""), loops("frictionless", fl, "μ = 0, ")};
}

// Shears of the first sample at one saved phi at small mu, and one frictionless (none when its
// gamma0 is 0).
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const double mu = p.real("figures.S3.mu"), phi = p.real("figures.S3.phi");
  const double frictionless_g0 = p.real("figures.S3.frictionless_gamma0");
  jobs.require_mu(mu, "figures.S3.mu");
  if (frictionless_g0 > 0.0) jobs.require_mu(0.0, "figures.S3.frictionless_gamma0");
  jobs.require_saved_phi(phi, "figures.S3.phi");
  f.param("mu", mu);
  f.param("phi", phi);
  for (double g0 : p.reals("figures.S3.gamma0")) f.add("shear", jobs.shear_at_phi(mu, 0, phi, g0, {}));
  if (frictionless_g0 > 0.0) f.add("frictionless", jobs.shear_at_phi(0.0, 0, phi, frictionless_g0, {}));
}

// The preset keys of Fig S3.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.S3.mu", Kind::kReal, above(0), {}, "1.0e-6", "Fig S3: friction"},
      {"figures.S3.phi", Kind::kReal, packing_fraction(), {}, "0.87", "Fig S3: packing fraction"},
      {"figures.S3.gamma0", Kind::kRealList, strain_amplitude(), {}, "[3.0e-6, 1.0e-6, 1.0e-7]", "Fig S3: amplitudes"},
      {"figures.S3.frictionless_gamma0", Kind::kReal, closed(0, 1), {}, "3.0e-6",
       "Fig S3: amplitude of the dotted frictionless loop (0: none, for a preset without mu = 0)"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& s3_product() {
  static const ProductSpec spec{
      .name = "S3",
      .description = "loops at small mu per gamma0, and a frictionless loop",
      .groups = {{"shear", "shear", "shears at a saved phi of the first sample, per gamma0"},
                 {"frictionless", "shear", "the mu = 0 shear at the same phi (may be empty)"}},
      .params = {"mu", "phi"},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
  };
  return spec;
}

}  // namespace fj::products
