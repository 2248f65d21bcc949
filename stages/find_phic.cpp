// find_phic: the jamming point of one (mu, sample) (SPEC §4): the smallest saved phi of a compress
// artifact whose G exceeds find_phic.G_th. With find_phic.method = dynamic (the paper's), G at
// gamma0 = find_phic.gamma0 by a coarse-then-fine scan of the saved states
// (analysis/JammingPoint.h), each G from a shear run in process (the same run as the shear stage,
// pipeline/ShearSettings.h); with static, G_static of every state from the compression's linear
// artifact (SPEC §7: the limit gamma0, omega -> 0, free of kinetic noise). Stores phi_c, Z0 and
// every phi tried.
//
//   build/bin/find_phic --params params/smoke.yaml --in <compress key or file>
//   build/bin/find_phic --params params/smoke.yaml --set find_phic.method=static
//       --in <compress> --linear <linear artifact of that compress artifact>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "analysis/Format.h"
#include "analysis/JammingPoint.h"
#include "analysis/Moduli.h"
#include "pipeline/LinearArtifact.h"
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

constexpr double kStaticPhase = 3.0;  // every saved state, G from the linear artifact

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
  std::string input, linear_input;
  app.add_option("--in", input, "a compress artifact: file or key")->required();
  app.add_option("--linear", linear_input,
                 "with find_phic.method = static: the linear artifact of the --in compress "
                 "artifact (file or key)");

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "compress")
      throw pipeline::InputError("--in must be a compress artifact, not " + in.provenance.stage +
                                 " (" + in.file.string() + ")");
    const store::Table index = store::get_table(in.content, "states/index");
    const std::vector<double>& grid = index.column("phi");
    const double mu = YAML::Load(in.provenance.parameters)["compress"]["mu"].as<double>();
    const bool by_static = pipeline::static_phi_c(p);
    const double gamma0 = by_static ? 0.0 : p.real("find_phic.gamma0");
    const double g_th = p.real("find_phic.G_th");
    std::optional<pipeline::LinearInput> statics;
    if (by_static != !linear_input.empty())
      throw pipeline::InputError(by_static ? "find_phic.method = static needs --linear"
                                           : "--linear is read only with find_phic.method = static");
    if (by_static) {
      statics = pipeline::linear_input(pipeline::read_input(options.root, linear_input));
      if (statics->sample != in.provenance.key || statics->states.size() != grid.size())
        throw pipeline::InputError("--linear must be the linear artifact of the --in compress "
                                   "artifact " + in.file.string());
    }

    const pipeline::RunKey key =
        pipeline::find_phic_key(p, in.provenance.key, statics ? statics->key : "");
    const protocol::ShearSpec spec = pipeline::shear_spec(p, mu, gamma0, options.threads);

    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, [&] {
      std::map<double, double> g_loss;  // by phi, for the trials table
      int done = 0;
      const auto g_static = [&](double phi) { return statics->at(phi)->g; };
      const auto g_dynamic = [&](double phi) {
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
      // Static: every state is known, so the scan is every state in order (stride 1).
      const analysis::JammingPointResult jp =
          by_static ? analysis::find_jamming_point(grid, g_static,
                                                   {.g_threshold = g_th, .coarse_stride = 1})
                    : analysis::find_jamming_point(grid, g_dynamic, {.g_threshold = g_th});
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
      // phi_c is known only to the save grid's step there: its error is step / sqrt 12 (a
      // uniform distribution over the step below it). The other values are exact (error 0;
      // flags and counts: NaN).
      const std::size_t k = jp.index;
      const double step = k > 0 ? grid[k] - grid[k - 1] : (grid.size() > 1 ? grid[1] - grid[0] : NAN);
      store::FitResult scalars;
      scalars.add("phi_c", jp.phi_c, step / std::sqrt(12.0));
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
      scalars.add("shears", by_static ? 0.0 : static_cast<double>(jp.trials.size()), NAN);
      if (by_static) scalars.add("static", 1.0, NAN);
      store::put_fit(out, "fit/scalars", scalars);
      out.set_attribute("fit/scalars", "message", jp.message);

      // In the order tried; phase 0 coarse, 1 fine, 2 confirm; static: every state, phase 3.
      store::Table trials({"index", "phi", "G", "G_loss", "phase", "z", "z_raw"});
      if (by_static) {
        for (std::size_t k = 0; k < grid.size(); ++k)
          trials.add_row({static_cast<double>(k), grid[k], statics->states[k].g, NAN,
                          kStaticPhase, index.column("z")[k], index.column("z_raw")[k]});
      } else {
        for (const auto& t : jp.trials)
          trials.add_row({static_cast<double>(t.index), t.phi, t.g, g_loss.at(t.phi),
                          phase_code(t.phase), index.column("z")[t.index],
                          index.column("z_raw")[t.index]});
      }
      store::put_table(out, "trials", trials);
      out.set_attribute("trials", "phase_codes",
                        by_static ? std::vector<std::string>{"3 static: every saved state"}
                                  : std::vector<std::string>{"0 coarse", "1 fine", "2 confirm"});
      return out;
    });
  });
}
