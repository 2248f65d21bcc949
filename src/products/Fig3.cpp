// fig3: G against phi at one mu, a series per gamma0 (ascending), and phi_c.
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

// figures.fig3.cycles: [] or one count per figures.fig3.gamma0. A count equal to shear.cycles is
// no override, so that shear keeps the key it shares with Figs 4 and S4.
std::vector<ShearProtocol> protocols(const JobPlanner& jobs) {
  const params::Params& p = jobs.params();
  const auto& g0s = p.reals("figures.fig3.gamma0");
  const auto cycles = p.integers("figures.fig3.cycles");
  if (!cycles.empty() && cycles.size() != g0s.size())
    throw jobs.error("figures.fig3.cycles",
                     std::to_string(cycles.size()) + " counts for " + std::to_string(g0s.size()) +
                         " amplitudes; give one per figures.fig3.gamma0, in its order, or [] "
                         "(shear.cycles for every one)");
  std::vector<ShearProtocol> out(g0s.size());
  for (std::size_t i = 0; i < cycles.size(); ++i)
    if (cycles[i] != p.integer("shear.cycles")) out[i].cycles = cycles[i];
  return out;
}

// Shears of the first sample at saved phi and at its phi_c + dphi, per gamma0, and its phi_c.
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const double mu = p.real("figures.fig3.mu");
  jobs.require_mu(mu, "figures.fig3.mu");
  f.param("mu", mu);
  const auto& g0s = p.reals("figures.fig3.gamma0");
  const auto cycles = protocols(jobs);
  for (std::size_t i = 0; i < g0s.size(); ++i) {
    for (double phi : jobs.phis("figures.fig3.phi")) f.add("shear", jobs.shear_at_phi(mu, 0, phi, g0s[i], cycles[i]));
    for (double dphi : p.reals("figures.fig3.dphi"))
      f.add("shear", jobs.shear_at_dphi(mu, 0, dphi, g0s[i], cycles[i]));
  }
  f.add("phic", jobs.find_phic(mu, 0, {}));
}

// The preset keys of Fig 3.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.fig3.mu", Kind::kReal, at_least(0), {}, "1.0e-2", "Fig 3: G vs phi at this mu"},
      {"figures.fig3.gamma0", Kind::kRealList, strain_amplitude(), {}, "[1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3]", "Fig 3: amplitudes"},
      {"figures.fig3.phi", Kind::kRealList, packing_fraction(), {}, "[0.83, 0.835, 0.838, 0.84, 0.842, 0.845, 0.85, 0.86, 0.87]",
       "Fig 3: packing fractions (saved states of the compression)"},
      {"figures.fig3.dphi", Kind::kRealList, distance_to_jamming(), {}, "[]",
       "Fig 3: more states, at phi_c + dphi of the sample (the shears of Fig 4 at the same "
       "dphi, run once; []: none)",
       false, true},
      {"figures.fig3.cycles", Kind::kIntegerList, closed(1, 1000), {}, "[]",
       "Fig 3: shear.cycles of the shears at each figures.fig3.gamma0, one count per amplitude "
       "in its order (near phi_c the first cycles at a small amplitude are the start-up; []: "
       "shear.cycles for every one)",
       false, true},
  };
}
// clang-format on

}  // namespace

const ProductSpec& fig3_product() {
  static const ProductSpec spec{
      .name = "fig3",
      .description = "G against phi at one mu, per gamma0, with phi_c",
      .groups = {{"shear", "shear", "shears over figures.fig3.phi and phi_c + figures.fig3.dphi of the first sample, per gamma0"},
                 {"phic", "find_phic", "the first sample's find_phic"}},
      .params = {"mu"},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
      .report_sections = {{"shear", ReportSection::jump_shears}, {"phic", ReportSection::jump_phic}},
      .report_params = {{"mu", ReportParam::jump_mu}},
  };
  return spec;
}

}  // namespace fj::products
