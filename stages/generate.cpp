// generate: N disks placed at random at phi_I from a seed, relaxed to T < T_th (SPEC §4).
//
//   build/bin/generate --params params/smoke.yaml --seed 1

#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/cli/GenerateSettings.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/paths/OutPath.h"
#include "products/Registry.h"
#include "protocol/Generate.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"generate: random placement of N bidisperse disks at phi_I from a seed, relaxed "
               "by the damped dynamics (no shear, no friction; the normal law model.kn, "
               "model.eta_n) until T < T_th, or with relax.method = fire by FIRE to rest "
               "(docs/rest.md). Writes one state artifact; prints its path.",
               "generate"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::int64_t seed = 0;
  app.add_option("--seed", seed, "placement seed (one sample)")->required()
      ->check(pipeline::integer_in(pipeline::range_of("generate.seeds")));

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const pipeline::RunKey key = pipeline::generate_key(p, seed);

    const protocol::GenerateSpec spec =
        pipeline::generate_spec(p, seed, pipeline::integrator(p, options));
    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      store::Content out;
      pipeline::put_generated(out, protocol::generate(spec));
      return out;
    });
  });
}
