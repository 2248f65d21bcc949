// find_phic: the jamming point of one (mu, sample) (SPEC §4): the smallest saved phi of a compress
// artifact whose G exceeds find_phic.G_th. With find_phic.method = dynamic (the paper's), G at
// gamma0 = find_phic.gamma0 by a coarse-then-fine scan of the saved states
// (analysis/JammingPoint.h), each G from a shear run in process (the same run as the shear stage,
// pipeline/cli/ShearSettings.h); with static, G_static of every state from the compression's linear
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
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/cli/FindPhicSettings.h"
#include "pipeline/cli/ShearSettings.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/runs/JammingScan.h"
#include "pipeline/runs/ShearMeasurement.h"
#include "products/Registry.h"
#include "protocol/ShearRun.h"

using namespace fj;

namespace {

using fj::analysis::fmt_g;

pipeline::PhicPhase phase_of(analysis::ScanPhase phase) {
  switch (phase) {
    case analysis::ScanPhase::kCoarse:
      return pipeline::PhicPhase::kCoarse;
    case analysis::ScanPhase::kFine:
      return pipeline::PhicPhase::kFine;
    case analysis::ScanPhase::kConfirm:
      return pipeline::PhicPhase::kConfirm;
  }
  throw std::logic_error("find_phic: unknown scan phase");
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
      "and the table trials (every phi tried with its G); prints the artifact path. On a "
      "compression made under relax.rule = rest, a state the rule classed unjammed (P below "
      "relax.P_floor) is below phi_c whatever its G, and is not sheared (docs/rest.md). Exit 1 "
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
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "compress")
      throw pipeline::InputError("--in must be a compress artifact, not " + in.provenance.stage +
                                 " (" + in.file.string() + ")");
    const pipeline::CompressInput compress = pipeline::compress_input(in);
    pipeline::law_of_compress_input(in, p);  // the params' model.* must be the compression's
    const std::vector<double> grid = compress.phis();
    const double mu = compress.mu;
    const pipeline::JammingSearch search = pipeline::jamming_search(p);
    const bool by_static = search.by_static;
    const double gamma0 = search.gamma0, g_th = search.g_threshold;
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
        pipeline::find_phic_key(p, in.provenance.key, statics ? statics->key : "",
                                compress.relax_rule);
    // The shear of the dynamic method (the static one reads no shear params: not in its key).
    std::optional<protocol::ShearSpec> spec;
    if (!by_static) spec = pipeline::shear_spec(p, mu, gamma0, options.threads);

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      std::map<double, double> g_loss;  // by phi, for the trials table
      int done = 0;
      const auto g_static = [&](std::size_t k) { return statics->states[k].g; };
      const auto g_dynamic = [&](std::size_t k) {
        const double phi = grid[k];
        const dem::SystemState state = pipeline::compress_state(in, k);
        const pipeline::ShearMeasurement m =
            pipeline::shear_and_measure(state, *spec, [&](std::uint64_t step, std::uint64_t total) {
              if (step % 1000000 == 0 && step > 0)  // the paper's shears are ~2.5e6 steps
                std::fprintf(stderr, "[find_phic] phi = %.5f: step %llu of %llu\n", phi,
                             static_cast<unsigned long long>(step),
                             static_cast<unsigned long long>(total));
            });
        g_loss[phi] = m.reported().loss;
        std::fprintf(stderr, "[find_phic] mu = %s, shear %d: phi = %.5f, G = %.4e (G_th %.1e)\n",
                     fmt_g(mu).c_str(), ++done, phi, m.reported().storage, g_th);
        return m.reported().storage;
      };
      // Static: every state is known, so the scan is every state in order (stride 1).
      const analysis::JammingPointResult jp =
          by_static ? pipeline::scan_jamming_point(compress, g_static,
                                                   {.g_threshold = g_th, .coarse_stride = 1})
                          .point
                    : pipeline::scan_jamming_point(compress, g_dynamic, {.g_threshold = g_th})
                          .point;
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

      pipeline::PhicResult result;
      const pipeline::CompressRow& at = compress.index[jp.index];
      result.phi_c = jp.phi_c;
      result.phi_c_error = analysis::phi_c_grid_error(grid, jp.index);
      result.z0 = at.z;
      result.z0_raw = at.z_raw;
      result.pressure = at.pressure;
      result.mu = mu;
      result.gamma0 = gamma0;
      result.g_th = g_th;
      result.index = jp.index;
      result.found = jp.found;
      result.at_grid_start = jp.at_grid_start;
      result.step_confirmed = jp.step_confirmed;
      result.grid_size = grid.size();
      result.shears = by_static ? 0 : jp.trials.size();
      result.by_static = by_static;
      result.message = jp.message;
      // In the order tried; static: every state.
      if (by_static) {
        for (std::size_t k = 0; k < grid.size(); ++k)
          result.trials.push_back({k, grid[k], statics->states[k].g, NAN,
                                   pipeline::PhicPhase::kStatic, compress.index[k].z,
                                   compress.index[k].z_raw});
      } else {
        for (const auto& t : jp.trials)
          result.trials.push_back({t.index, t.phi, t.g,
                                   g_loss.count(t.phi) ? g_loss.at(t.phi) : NAN,  // NaN: not sheared
                                   phase_of(t.phase),
                                   compress.index[t.index].z, compress.index[t.index].z_raw});
      }
      store::Content out;
      pipeline::put_phic(out, result);
      return out;
    });
  });
}
