// The report (stages/report.cpp, src/report/): every figure's inputs, and its own groups.
#include "products/ProtocolChains.h"
#include "products/JobPlanner.h"
#include "products/ManifestWriter.h"
#include "products/ProductSpec.h"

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
      .plan = plan,
      .report_sections = {{"trelax.phic", ReportSection::protocol_phic},
                          {"static.linear", ReportSection::statics}},
      .carries_figures = true,
  };
  return spec;
}

}  // namespace fj::products
