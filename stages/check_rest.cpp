// check_rest: do the saved states of a compression stay what they are? Each chosen state is
// relaxed --time more (the damped dynamics of the compression's own law; with
// --set relax.method=fire, FIRE iterations instead) and its class (rigid,
// unjammed, flowing), G_static, static pressure and force ratio are printed before and after,
// one tab-separated row per state; the summary line says how many kept their class and their
// G_static to --rtol (docs/rest.md, "Checking a compression"). Reads the store, writes nothing
// (so it has no --out).
//
//   build/bin/check_rest --params params/smoke.yaml --in <compress key or file> --time 5000
//   build/bin/check_rest ... --phi-min 0.83 --phi-max 0.845        (the states in a window)

#include <cstdio>
#include <vector>

#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/cli/LinearSettings.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/RelaxSettings.h"
#include "pipeline/cli/StageCli.h"
#include "products/Registry.h"
#include "protocol/RestCheck.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"check_rest: relax each saved state of a compress artifact --time more (the "
               "damped dynamics; with relax.method = fire, --time / dt FIRE iterations) and say "
               "whether it keeps its class (rigid, unjammed, flowing) and its G_static to "
               "--rtol. Prints one tab-separated row per state on stdout and a summary on "
               "stderr; exit 0 when every state kept both, 3 when some did not.", "check_rest"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  app.remove_option(app.get_option("--out"));  // it stores nothing: there is no artifact to copy
  std::string input;
  double time = 5000.0, rtol = 0.01;
  double phi_min = 0.0, phi_max = 1.0;
  app.add_option("--in", input, "the compression: artifact file or key")->required();
  app.add_option("--time", time, "tau of relaxation added to each state (default 5000)")
      ->check(pipeline::real_in({1e-3, 1e7, true, true}));
  app.add_option("--rtol", rtol, "relative change of G_static still called kept (default 0.01)")
      ->check(pipeline::real_in({0.0, 10.0, true, true}));
  app.add_option("--phi-min", phi_min, "check the saved states with phi >= this")
      ->check(pipeline::real_in({0.0, 1.0, true, true}));
  app.add_option("--phi-max", phi_max, "check the saved states with phi <= this")
      ->check(pipeline::real_in({0.0, 1.0, true, true}));

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const store::Artifact in = pipeline::read_input(options.root, input, false);
    const pipeline::CompressInput index = pipeline::compress_input(in);
    const dem::ContactLaw law = pipeline::law_of_compress_input(in, p);
    const dem::IntegratorSettings integrator = pipeline::integrator(p, options);
    const dem::RelaxSettings relax = pipeline::window_relax_settings(p);  // the window's method
    const linear::StaticOptions solve = pipeline::static_options(p);

    std::vector<std::size_t> chosen;
    for (std::size_t k = 0; k < index.index.size(); ++k)
      if (index.index[k].phi >= phi_min - 1e-12 && index.index[k].phi <= phi_max + 1e-12)
        chosen.push_back(k);
    if (chosen.empty())
      throw pipeline::InputError(in.file.string() + " has no saved state with phi in [" +
                                 std::to_string(phi_min) + ", " + std::to_string(phi_max) + "]");

    std::printf("state\tphi\tclass_before\tclass_after\tG_before\tG_after\tG_change\t"
                "P_before\tP_after\tforce_ratio_before\tforce_ratio_after\tz_before\tz_after\t"
                "kept\tG_stuck_before\tG_stuck_after\tG_stuck_change\tsliding_before\t"
                "sliding_after\tmax_displacement\tcontacts_made\tcontacts_broken\tchanged_overlap\n");
    std::size_t kept = 0, done = 0;
    for (std::size_t k : chosen) {
      const protocol::RestCheck c =
          protocol::check_rest(pipeline::compress_state(in, k), law, integrator, time, solve,
                               relax);
      const bool ok = c.kept(rtol);
      kept += ok;
      std::printf("%zu\t%.6f\t%s\t%s\t%.6e\t%.6e\t%+.3e\t%.4e\t%.4e\t%.3e\t%.3e\t%.4f\t%.4f\t%d\t"
                  "%.6e\t%.6e\t%+.3e\t%zu\t%zu\t%.3e\t%zu\t%zu\t%.3e\n",
                  k, index.index[k].phi, linear::to_string(c.before.status).c_str(),
                  linear::to_string(c.after.status).c_str(), c.before.g, c.after.g, c.g_change(),
                  c.before.rest.pressure, c.after.rest.pressure, c.before.rest.force_ratio,
                  c.after.rest.force_ratio, c.before.z, c.after.z, ok ? 1 : 0, c.before.g_stuck, c.after.g_stuck,
                  c.g_stuck_change(), c.before.sliding, c.after.sliding, c.max_displacement,
                  c.contacts_made, c.contacts_broken, c.changed_overlap);
      std::fflush(stdout);
      std::fprintf(stderr, "[check_rest] %zu/%zu phi = %.5f: %s -> %s, G %+.2e\n", ++done,
                   chosen.size(), index.index[k].phi, linear::to_string(c.before.status).c_str(),
                   linear::to_string(c.after.status).c_str(), c.g_change());
    }
    std::fprintf(stderr, "[check_rest] %zu of %zu states kept their class and G_static to %g "
                 "after %g tau more\n", kept, chosen.size(), rtol, time);
    return kept == chosen.size() ? 0 : 3;
  });
}
