// The report (stages/report.cpp, src/report/): every figure's inputs, and its own groups.
#include "params/Ranges.h"
#include "products/G0Fit.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"
#include "products/ProtocolChains.h"

namespace fj::products {

namespace {

// Every product planned before it (their groups and params under "<product>.<name>"), the
// protocol variants' phi_c, and the static response of every compression the figures use: the
// report sets G_static beside the dynamic G of each sheared state (SPEC §7).
void plan(JobPlanner& jobs, ManifestWriter& report) {
  for (const pipeline::Manifest* m : jobs.planned()) {
    for (const auto& [name, value] : m->params) report.param(m->product + "." + name, value);
    for (const auto& in : m->inputs) report.add(m->product + "." + in.group, in.key);
  }
  const ProtocolChains pc = protocol_chains(jobs);
  for (const Chain& v : pc.chains)
    for (double mu : pc.mus)
      for (std::size_t s = 0; s < pc.samples; ++s) report.add("trelax.phic", jobs.find_phic(mu, s, v));
  for (const auto& [mu, s] : jobs.preset_compressions()) report.add("static.linear", jobs.linear(mu, s, {}));
}

// The preset keys of the report (SPEC §4: phi_c and Z0 depend on the relaxation protocol).
// clang-format off
std::vector<params::Rule> keys() {
  using namespace params;
  return {
      {"report.t_relax_min", Kind::kRealList, at_least(0), {}, "[50.0]",
       "other relax.t_relax_min values: Figs 5/S5/S7's compressions and phi_c are rerun with "
       "each (under the cold rule), and the report sets their phi_c(mu) and Z0(mu) beside the "
       "preset's ([]: none)",
       false, true},
      {"report.rest_force_tol", Kind::kRealList, left_open(0, 1), {}, "[]",
       "other tolerances of the rule of rest, paired with report.rest_P_floor: the protocol "
       "table's compressions are rerun under relax.rule = rest with each pair (docs/rest.md)",
       false, true},
      {"report.rest_P_floor", Kind::kRealList, open(0, 1e-2), {}, "[]",
       "the relax.P_floor of each report.rest_force_tol", false, true},
      {"report.fire_force_tol", Kind::kRealList, left_open(0, 1), {}, "[]",
       "tolerances of the rule of rest relaxed by FIRE, paired with report.fire_P_floor: the "
       "protocol table's compressions (and their generate) are rerun under relax.method = fire, "
       "relax.rule = rest with each pair (the protocol figure)",
       false, true},
      {"report.fire_P_floor", Kind::kRealList, open(0, 1e-2), {}, "[]",
       "the relax.P_floor of each report.fire_force_tol", false, true},
      {"report.t_relax_N", Kind::kInteger, closed(0, 1e7), {}, "0",
       "the N the protocol table's compressions run at (0: generate.N); another N must be one "
       "of finite_size.N, whose chain under the preset's rule is then the table's row beside "
       "them (the old rule compared at an N that costs less than the preset's)",
       true},
      {"report.t_relax_mu", Kind::kRealList, at_least(0), {}, "[]",
       "the friction values rerun at each report.t_relax_min (each in " + kSweepMu + "; []: every " +
           kSweepMu + ")",
       false, true},
  };
}
// clang-format on

}  // namespace

const ProductSpec& report_product() {
  static const ProductSpec spec{
      .name = "report",
      .kind = ProductKind::report,
      .description = "the paper's claims beside ours, with verdicts (report.md)",
      .groups = {{"trelax.phic", "find_phic",
                  "find_phic after compressions of other relaxation times and rules "
                  "(report.t_relax_min, report.rest_force_tol and report.rest_P_floor, "
                  "report.fire_force_tol and report.fire_P_floor)"},
                 {"static.linear", "linear",
                  "the static response of every compression the figures use (G_static)"}},
      .keys = keys(),
      .plan = plan,
      .report_sections = {{"trelax.phic", ReportSection::protocol_phic},
                          {"static.linear", ReportSection::statics}},
      .carries_figures = true,
  };
  return spec;
}

}  // namespace fj::products
