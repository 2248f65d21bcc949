// find_phic: the jamming point of one (mu, sample) (SPEC §4): the smallest saved phi of a compress
// artifact whose G at gamma0 = find_phic.gamma0 exceeds find_phic.G_th, by a coarse-then-fine
// scan of the saved states (analysis/JammingPoint.h), each G from a shear run in process (the
// same run as the shear stage, pipeline/ShearSettings.h). Stores phi_c, Z0 and every phi tried.
//
//   build/bin/find_phic --params params/smoke.yaml --in <compress key or file>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/Format.h"
#include "analysis/JammingPoint.h"
#include "analysis/Moduli.h"
#include "pipeline/ShearSettings.h"
#include "pipeline/StageCli.h"
#include "pipeline/StageKeys.h"
#include "protocol/ShearRun.h"
#include "store/FitResult.h"
#include "store/StateIO.h"
#include "store/Table.h"

using namespace fj;

namespace {

using fj::analysis::fmt_g;

double phase_code(analysis::ScanPhase phase) {
  switch (phase) {
    case analysis::ScanPhase::kCoarse:
      return 0.0;
    case analysis::ScanPhase::kFine:
      return 1.0;
    case analysis::ScanPhase::kConfirm:
      return 2.0;
  }
  return NAN;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "find_phic: phi_c of one (mu, sample) = the smallest phi saved in a compress artifact whose "
      "storage modulus G at gamma0 = find_phic.gamma0 exceeds find_phic.G_th (SPEC §4). Scans "
      "the saved states coarse-then-fine (every ~sqrt(n)-th state, then every state in the "
      "bracket, then 2 states above to confirm the step), running the shear of the shear stage "
      "in process for each (model.*, shear.omega, shear.cycles, shear.samples_per_cycle, "
      "integrator.*; G of the last cycle). Stores fit/scalars (phi_c, Z0, Z0_raw, mu, flags) "
      "and the table trials (every phi tried with its G); prints the artifact path. Exit 1 "
      "when no saved phi jams.",
      "find_phic"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::string input;
  app.add_option("--in", input, "a compress artifact: file or key")->required();

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "compress")
      throw pipeline::InputError("--in must be a compress artifact, not " + in.provenance.stage +
                                 " (" + in.file.string() + ")");
    const store::Table index = store::get_table(in.content, "states/index");
    const std::vector<double>& grid = index.column("phi");
    const double mu = YAML::Load(in.provenance.parameters)["compress"]["mu"].as<double>();
    const double gamma0 = p.real("find_phic.gamma0");
    const double g_th = p.real("find_phic.G_th");

    const pipeline::RunKey key = pipeline::find_phic_key(p, in.provenance.key);
    const protocol::ShearSpec spec = pipeline::shear_spec(p, mu, gamma0, options.threads);

    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, [&] {
      std::map<double, double> g_loss;  // by phi, for the trials table
      int done = 0;
      const auto g_of_phi = [&](double phi) {
        const auto it = std::lower_bound(grid.begin(), grid.end(), phi);
        const std::size_t k = static_cast<std::size_t>(it - grid.begin());
        const dem::SystemState state =
            store::get_state(in.content, "states/" + std::to_string(k) + "/");
        const protocol::ShearRecord r =
            protocol::shear(state, spec, [&](std::uint64_t step, std::uint64_t total) {
              if (step % 1000000 == 0 && step > 0)  // the paper's shears are ~2.5e6 steps
                std::fprintf(stderr, "[find_phic] phi = %.5f: step %llu of %llu\n", phi,
                             static_cast<unsigned long long>(step),
                             static_cast<unsigned long long>(total));
            });
        const auto cycles =
            analysis::moduli_per_cycle(r.time, r.shear_stress, {gamma0, spec.omega, 0.0});
        g_loss[phi] = cycles.back().loss;
        std::fprintf(stderr, "[find_phic] mu = %s, shear %d: phi = %.5f, G = %.4e (G_th %.1e)\n",
                     fmt_g(mu).c_str(), ++done, phi, cycles.back().storage, g_th);
        return cycles.back().storage;
      };
      const analysis::JammingPointResult jp =
          analysis::find_jamming_point(grid, g_of_phi, {.g_threshold = g_th});
      if (!jp.found) {
        const auto best = std::max_element(jp.trials.begin(), jp.trials.end(),
                                           [](const auto& a, const auto& b) { return a.g < b.g; });
        throw std::runtime_error("no saved phi of " + in.file.string() +
                                 " jams (mu = " + fmt_g(mu) + ", phi " + fmt_g(grid.front()) +
                                 ".." + fmt_g(grid.back()) + "): the largest G found is " +
                                 fmt_g(best->g) + " at phi = " + fmt_g(best->phi) +
                                 ", G_th = " + fmt_g(g_th) + "; " + jp.message);
      }
      std::fprintf(stderr, "[find_phic] %s\n", jp.message.c_str());

      store::Content out;
      store::FitResult scalars;  // exact values: their error is 0 (flags and counts: NaN)
      scalars.add("phi_c", jp.phi_c, 0.0);
      scalars.add("Z0", index.column("z")[jp.index], 0.0);
      scalars.add("Z0_raw", index.column("z_raw")[jp.index], 0.0);
      scalars.add("pressure", index.column("pressure")[jp.index], 0.0);
      scalars.add("mu", mu, 0.0);
      scalars.add("gamma0", gamma0, 0.0);
      scalars.add("G_th", g_th, 0.0);
      scalars.add("index", static_cast<double>(jp.index), NAN);
      scalars.add("found", jp.found ? 1.0 : 0.0, NAN);
      scalars.add("at_grid_start", jp.at_grid_start ? 1.0 : 0.0, NAN);
      scalars.add("step_confirmed", jp.step_confirmed ? 1.0 : 0.0, NAN);
      scalars.add("grid_size", static_cast<double>(grid.size()), NAN);
      scalars.add("shears", static_cast<double>(jp.trials.size()), NAN);
      store::put_fit(out, "fit/scalars", scalars);
      out.set_attribute("fit/scalars", "message", jp.message);

      // In the order tried; phase 0 coarse, 1 fine, 2 confirm.
      store::Table trials({"index", "phi", "G", "G_loss", "phase", "z", "z_raw"});
      for (const auto& t : jp.trials)
        trials.add_row({static_cast<double>(t.index), t.phi, t.g, g_loss.at(t.phi),
                        phase_code(t.phase), index.column("z")[t.index],
                        index.column("z_raw")[t.index]});
      store::put_table(out, "trials", trials);
      out.set_attribute("trials", "phase_codes",
                        std::vector<std::string>{"0 coarse", "1 fine", "2 confirm"});
      return out;
    });
  });
}
