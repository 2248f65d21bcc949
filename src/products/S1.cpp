// S1: G and G'' against omega at one (mu, gamma0), a series per phi - phi_c (descending); and
// G_static of each series' state (the omega -> 0 limit) at the ends of its omega range. S2 plots
// the same tables (S2.cpp). converged: whether the shear's G converged over its cycles (its last
// two cycles' G differ by at most cycle_converged = 0.05 of the last; the first cycle, the
// start-up, is never compared): 1, 0, NaN when not known (fewer than 3 cycles); the report's rule.
#include <algorithm>
#include <cmath>

#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"
#include "report/ClaimSupport.h"

namespace fj::products {

namespace {

using figures::DataTable;
using figures::key_number;

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("mu");
  in.param("gamma0");
  const auto s = figures::shears(in, "shear");
  std::vector<double> converged;
  for (const std::vector<double>& cycles : figures::shear_cycles(in, "shear")) {
    switch (report::convergence(cycles)) {
      case report::Convergence::kConverged: converged.push_back(1.0); break;
      case report::Convergence::kNotConverged: converged.push_back(0.0); break;
      case report::Convergence::kNotKnown: converged.push_back(figures::kNaN); break;
    }
  }
  const auto phic = figures::phics(in, "phic", true);
  const auto statics = figures::linears(in, "linear");
  DataTable st("static", {"omega", "G_static", "G_stuck", "dphi", "phi", "key"}, true);
  std::vector<double> dphi_of;
  for (const auto& r : s) dphi_of.push_back(r.phi - figures::phi_c_of_shear(in, phic, r));
  // phi - phi_c carries the rounding of both; offsets that differ by < 1e-9 are one series.
  std::vector<double> levels;
  for (double d : dphi_of) {
    if (std::none_of(levels.begin(), levels.end(), [&](double l) { return std::fabs(l - d) < 1e-9; }))
      levels.push_back(d);
  }
  std::sort(levels.rbegin(), levels.rend());
  DataTable t("G", {"omega", "G", "G_loss", "dphi", "phi", "phi_c", "mu", "gamma0", "key", "converged"}, true);
  for (double level : levels) {
    t.add_series("φ − φ_c = " + key_number(level));
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (std::fabs(dphi_of[k] - level) < 1e-9) rows.push_back(k);
    std::stable_sort(rows.begin(), rows.end(),
                     [&](std::size_t a, std::size_t b) { return s[a].omega < s[b].omega; });
    for (std::size_t k : rows)
      t.add_row({s[k].omega, s[k].g, s[k].g_loss, dphi_of[k], s[k].phi, s[k].phi - dphi_of[k],
                 s[k].mu, s[k].gamma0, s[k].key, converged[k]});
    st.add_series("G_{static}, φ − φ_c = " + key_number(level));
    const pipeline::LinearInput* l =
        rows.empty() ? nullptr : figures::linear_of(statics, s[rows[0]].sample);
    const pipeline::LinearState* state = l ? l->at(s[rows[0]].phi) : nullptr;
    if (state)
      for (std::size_t k : {rows.front(), rows.back()})
        st.add_row({s[k].omega, state->g, state->g_stuck, level, s[k].phi, l->key});
  }
  return {t, st};
}

// Shears of the first sample at phi_c + dphi, per omega, its phi_c, and its static response (the
// omega -> 0 line). S2 draws the same (S2.cpp).
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const double mu = p.real("figures.S1.mu"), g0 = p.real("figures.S1.gamma0");
  jobs.require_mu(mu, "figures.S1.mu");
  f.param("mu", mu);
  f.param("gamma0", g0);
  for (double dphi : p.reals("figures.S1.dphi"))
    for (double omega : p.reals("figures.S1.omega"))
      f.add("shear", jobs.shear_at_dphi(mu, 0, dphi, g0, {omega, {}}));
  f.add("phic", jobs.find_phic(mu, 0, {}));
  f.add("linear", jobs.linear(mu, 0, {}));
}

// The preset keys of Figs S1 and S2.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.S1.mu", Kind::kReal, above(0), {}, "1.0", "Figs S1, S2: friction"},
      {"figures.S1.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-7", "Figs S1, S2: amplitude"},
      {"figures.S1.dphi", Kind::kRealList, distance_to_jamming(), {}, "[0.03, 0.003, 0.0003]",
       "Figs S1, S2: phi - phi_c values"},
      {"figures.S1.omega", Kind::kRealList, shear_frequency(), {}, "[1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1]",
       "Figs S1, S2: angular frequencies"},
  };
}
// clang-format on

}  // namespace

const ProductSpec& s1_product() {
  static const ProductSpec spec{
      .name = "S1",
      .description = "G against omega at one mu and gamma0, per phi - phi_c",
      .groups = {{"shear", "shear", "shears at phi_c + dphi of the first sample, per omega"},
                 {"phic", "find_phic", "the first sample's find_phic"},
                 {"linear", "linear", "the first sample's static response: the omega -> 0 line"}},
      .params = {"mu", "gamma0"},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
      .report_sections = {{"shear", ReportSection::omega_shears}, {"phic", ReportSection::omega_phic}},
      .report_params = {{"mu", ReportParam::omega_mu}, {"gamma0", ReportParam::omega_gamma0}},
  };
  return spec;
}

}  // namespace fj::products
