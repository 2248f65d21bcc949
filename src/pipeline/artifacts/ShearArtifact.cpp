#include "pipeline/artifacts/ShearArtifact.h"

#include <cmath>
#include <stdexcept>

#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/cli/InputError.h"
#include "store/FitResult.h"
#include "store/StateIO.h"
#include "store/Table.h"

namespace fj::pipeline {

namespace {

const char* const kSeries = "observables/shear";
const char* const kCycles = "observables/cycles";
const char* const kLoop = "observables/loop";
const char* const kModuli = "results/moduli";

void require_shear(const store::Artifact& a) { require_layout_of_compress_child(a, kShearLayout); }

}  // namespace

std::string shear_final_prefix() { return "final/"; }

void put_shear_moduli(store::Content& content, const ShearModuli& m) {
  store::FitResult moduli;
  moduli.add("G", m.g, 0.0);
  moduli.add("G_loss", m.g_loss, 0.0);
  moduli.add("mu", m.mu, 0.0);
  moduli.add("phi", m.phi, 0.0);
  moduli.add("gamma0", m.gamma0, 0.0);
  store::put_fit(content, kModuli, moduli,
                 {{"G", "k_n"}, {"G_loss", "k_n"}, {"mu", "1"}, {"phi", "1"}, {"gamma0", "1"}});
}

void put_shear(store::Content& out, const protocol::ShearRecord& r,
               const std::vector<analysis::CycleModuli>& cycles,
               const analysis::StressStrainLoop& loop, double mu, double phi, double gamma0) {
  if (cycles.empty()) throw std::runtime_error("shear: no complete cycle recorded");
  store::Table series({"time", "strain", "shear_stress", "pressure", "sliding_fraction"});
  for (std::size_t k = 0; k < r.time.size(); ++k)
    series.add_row({r.time[k], r.strain[k], r.shear_stress[k], r.pressure[k], r.sliding_fraction[k]});
  store::put_table(out, kSeries, series,
                   {{"time", "tau"}, {"strain", "1"}, {"shear_stress", "k_n"}, {"pressure", "k_n"},
                    {"sliding_fraction", "1"}});
  store::Table per_cycle({"cycle", "G", "G_loss", "Z", "Z_raw"});
  for (std::size_t c = 0; c < cycles.size(); ++c)
    per_cycle.add_row({static_cast<double>(cycles[c].cycle), cycles[c].storage, cycles[c].loss,
                       c < r.z.size() ? r.z[c] : NAN, c < r.z_raw.size() ? r.z_raw[c] : NAN});
  store::put_table(out, kCycles, per_cycle,
                   {{"cycle", "1"}, {"G", "k_n"}, {"G_loss", "k_n"}, {"Z", "1"}, {"Z_raw", "1"}});
  store::Table loop_table({"strain", "stress_change"});
  for (std::size_t k = 0; k < loop.gamma.size(); ++k) loop_table.add_row({loop.gamma[k], loop.dsigma[k]});
  store::put_table(out, kLoop, loop_table, {{"strain", "1"}, {"stress_change", "k_n"}});
  const analysis::CycleModuli& reported = analysis::reported_cycle(cycles);
  put_shear_moduli(out, {reported.storage, reported.loss, mu, phi, gamma0});
  store::put_state(out, r.final_state, shear_final_prefix());
  set_layout(out, kShearLayout);
}

ShearInput shear_input(const store::Artifact& a) {
  require_shear(a);
  const store::FitResult m = store::get_fit(a.content, kModuli);
  return {a.provenance.key,
          a.provenance.input_keys[0],
          a.file,
          m.at("mu").value,
          m.at("phi").value,
          m.at("gamma0").value,
          m.at("G").value,
          m.at("G_loss").value,
          recorded_real(a, "shear.omega").value_or(std::nan(""))};
}

ShearLoop shear_loop(const store::Artifact& a) {
  require_shear(a);
  const store::Table loop = store::get_table(a.content, kLoop);
  return {loop.column("strain"), loop.column("stress_change")};
}

std::vector<double> shear_cycle_g(const store::Artifact& a) {
  require_shear(a);
  return store::get_table(a.content, kCycles).column("G");
}

std::vector<double> shear_cycle_g_or_none(const store::Artifact& a) {
  require_shear(a);
  if (!a.content.has(std::string(kCycles) + "/G")) return {};
  return shear_cycle_g(a);
}

}  // namespace fj::pipeline
