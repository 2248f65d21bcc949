// S4: G against phi of two (or more) samples, in order of first appearance, with each phi_c; and
// G_static of each sample's saved states across its onset: from one state below its onset (its
// phi_c, or its first rigid state when that lies lower) through its largest phi, as the
// supplement's Fig S4 draws G across phi_c, whatever phi the shears were run at. A state the rule
// of rest classed unjammed (still creeping at the pressure floor, docs/rest.md) is drawn at
// G = 0, below G_th, as find_phic takes it, whatever its stiffness matrix says.
#include <algorithm>
#include <cmath>

#include "figures/TableRows.h"
#include "params/Ranges.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

namespace fj::products {

namespace {

using figures::DataTable;
using figures::kNaN;
using pipeline::ShearInput;

// The index of the first saved state the static curve shows: the last one below the onset, so
// that the drop to G = 0 is in the figure (0 when none lies below).
std::size_t first_static(const pipeline::LinearInput& l, double phi_c) {
  double onset = std::isfinite(phi_c) ? phi_c : INFINITY;
  for (const auto& state : l.states)
    if (state.status == linear::ResponseStatus::kRigid && !state.unjammed_by_rule) {
      onset = std::min(onset, state.phi);
      break;
    }
  std::size_t first = 0;
  for (std::size_t k = 0; k < l.states.size(); ++k)
    if (l.states[k].phi < onset - 1e-9) first = k;
  return first;
}

std::vector<DataTable> tables(const figures::FigureInputs& in) {
  in.param("mu");
  in.param("gamma0");
  const auto s = figures::shears(in, "shear");
  const auto phic = figures::phics(in, "phic", true);
  const auto statics = figures::linears(in, "linear");
  DataTable st("static", {"phi", "G_static", "G_stuck", "status", "sample", "key",
                          "unjammed_by_rule"}, true);
  std::vector<std::string> samples;
  for (const auto& r : s)
    if (std::find(samples.begin(), samples.end(), r.sample) == samples.end())
      samples.push_back(r.sample);
  DataTable t("G", {"phi", "G", "G_loss", "sample", "mu", "gamma0", "key"}, true);
  DataTable pc("phic", {"sample", "phi_c", "Z0", "key"}, false);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    t.add_series("sample " + std::to_string(i + 1));
    const auto rows = figures::rows_where(
        s, [&](const auto& r) { return r.sample == samples[i]; }, &ShearInput::phi);
    for (const auto& r : rows)
      t.add_row({r.phi, r.g, r.g_loss, static_cast<double>(i + 1), r.mu, r.gamma0, r.key});
    const auto it = std::find_if(phic.begin(), phic.end(),
                                 [&](const auto& p) { return p.sample == samples[i]; });
    const double phi_c = it == phic.end() ? kNaN : it->phi_c;
    if (it == phic.end())
      pc.add_row({static_cast<double>(i + 1), kNaN, kNaN, std::string("none")});
    else
      pc.add_row({static_cast<double>(i + 1), it->phi_c, it->z0, it->key});
    st.add_series("sample " + std::to_string(i + 1) + ", G_{static}");
    if (const pipeline::LinearInput* l = figures::linear_of(statics, samples[i]))
      for (std::size_t k = first_static(*l, phi_c); k < l->states.size(); ++k) {
        const auto& state = l->states[k];
        st.add_row({state.phi, state.g, state.g_stuck,
                    static_cast<double>(static_cast<int>(state.status)),
                    static_cast<double>(i + 1), l->key, state.unjammed_by_rule ? 1.0 : 0.0});
      }
  }
  return {t, pc, st};
}

// Shears over saved phi and phi_c + dphi of two samples (the one there is, in a preset of one
// seed), each sample's phi_c and static response (G_static of every saved state).
void plan(JobPlanner& jobs, ManifestWriter& f) {
  const params::Params& p = jobs.params();
  const double mu = p.real("figures.S4.mu"), g0 = p.real("figures.S4.gamma0");
  jobs.require_mu(mu, "figures.S4.mu");
  f.param("mu", mu);
  f.param("gamma0", g0);
  for (std::size_t s = 0; s < std::min<std::size_t>(2, jobs.samples()); ++s) {
    for (double phi : jobs.phis("figures.S4.phi")) f.add("shear", jobs.shear_at_phi(mu, s, phi, g0, {}));
    for (double dphi : p.reals("figures.S4.dphi")) f.add("shear", jobs.shear_at_dphi(mu, s, dphi, g0, {}));
    f.add("phic", jobs.find_phic(mu, s, {}));
    f.add("linear", jobs.linear(mu, s, {}));
  }
}

// The preset keys of Fig S4.
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"figures.S4.mu", Kind::kReal, at_least(0), {}, "1.0e-2", "Fig S4: G vs phi, two samples"},
      {"figures.S4.gamma0", Kind::kReal, strain_amplitude(), {}, "1.0e-7", "Fig S4: amplitude"},
      {"figures.S4.phi", Kind::kRealList, packing_fraction(), {}, "[0.83, 0.835, 0.838, 0.84, 0.842, 0.845, 0.85, 0.86, 0.87]",
       "Fig S4: packing fractions"},
      {"figures.S4.dphi", Kind::kRealList, distance_to_jamming(), {}, "[]",
       "Fig S4: more states, at phi_c + dphi of each sample ([]: none)", false, true},
  };
}
// clang-format on

}  // namespace

const ProductSpec& s4_product() {
  static const ProductSpec spec{
      .name = "S4",
      .description = "G against phi of two samples, with their phi_c and G_static",
      .groups = {{"shear", "shear", "shears over figures.S4.phi and phi_c + figures.S4.dphi of two samples"},
                 {"phic", "find_phic", "each sample's find_phic"},
                 {"linear", "linear", "each sample's static response"}},
      .params = {"mu", "gamma0"},
      .keys = keys(),
      .tables = tables,
      .plan = plan,
  };
  return spec;
}

}  // namespace fj::products
