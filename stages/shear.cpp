// shear: oscillatory shear of a saved state (SPEC §4): gamma(t) = gamma0 (1 - cos omega t) for
// a number of cycles; stores sigma(t), G and G'' per cycle, the last cycle's stress-strain loop,
// Z and the sliding fraction.
//
//   build/bin/shear --params params/smoke.yaml --in <compress key or file> --phi 0.86 --gamma0 1e-6
//   build/bin/shear ... --in <compress key or file> --state 3 --gamma0 1e-6     (the 4th saved state)
//   build/bin/shear ... --in <convert key or file> --mu 0.01 --gamma0 1e-6      (its one state)

#include <cmath>
#include <cstdio>
#include <optional>

#include "analysis/Moduli.h"
#include "params/Ranges.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/ShearSettings.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/cli/StateInput.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/runs/ShearMeasurement.h"
#include "products/Registry.h"
#include "protocol/ShearRun.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"shear: oscillatory shear gamma(t) = gamma0 (1 - cos omega t) of one state: a "
               "saved state of a compress artifact (--phi, --phic with --dphi, or --state), or "
               "the one state of a single-state artifact (convert from-lammps, generate; with "
               "--mu). Stores sigma(t), G and G'' per cycle, the last cycle's loop, Z and the "
               "sliding fraction. Prints the artifact path.", "shear"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  pipeline::StateOptions in_options;
  pipeline::add_state_options(
      app, in_options,
      {"a state artifact, file or key: a compress artifact (choose the state with --phi, --phic "
       "or --state) or a single-state artifact (convert, generate; give --mu)",
       "the saved state of a compress artifact to shear: its index (0, 1, ... in the order "
       "saved) or its phi (as --phi)",
       "friction coefficient, for a single-state artifact only (a compress artifact's is its "
       "compress.mu)"});
  std::string phic_input;
  double phi = 0.0, dphi = 0.0, gamma0 = 0.0;
  auto* phi_opt = app.add_option("--phi", phi, "packing fraction of the saved state to shear")
                      ->check(pipeline::real_in(pipeline::range_of("compress.phi_max")));
  auto* phic_opt = app.add_option("--phic", phic_input,
                                  "a find_phic artifact of the same compression: shear at its "
                                  "phi_c + --dphi instead of at --phi");
  auto* dphi_opt = app.add_option("--dphi", dphi, "phi - phi_c, with --phic")
                       ->check(pipeline::real_in(params::distance_to_jamming()));
  auto* state_opt = in_options.state;
  phi_opt->excludes(phic_opt);
  state_opt->excludes(phi_opt)->excludes(phic_opt);
  phic_opt->needs(dphi_opt);
  dphi_opt->needs(phic_opt);
  app.add_option("--gamma0", gamma0, "strain amplitude (as figures.*.gamma0)")
      ->required()
      ->check(pipeline::real_in(pipeline::range_of("find_phic.gamma0")));

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const store::Artifact in = pipeline::read_input(options.root, in_options.input);
    // The state, its phi and mu, and the key, which holds the question as asked: --phi (or
    // --state <phi>, the same question), --state <index>, the find_phic artifact and --dphi, or
    // the single state and --mu.
    dem::SystemState state;
    double mu = 0.0, state_phi = 0.0;
    std::optional<pipeline::RunKey> key;
    if (pipeline::holds_one_state(in)) {
      mu = pipeline::single_state_friction(
          in, phi_opt->count() || phic_opt->count() || state_opt->count(),
          "--phi, --phic and --state", in_options.mu_given());
      state = pipeline::single_state(in);
      state_phi = state.packing_fraction();
      key = pipeline::shear_key_of_state(p, in.provenance.key, mu, gamma0);
    } else {
      pipeline::require_compress(in, in_options.mu_given().has_value(), "its own compress.mu");
      const pipeline::CompressInput compress = pipeline::compress_input(in);
      pipeline::law_of_compress_input(in, p);  // the params' model.* must be the compression's
      std::optional<std::size_t> index;
      if (state_opt->count()) {
        const pipeline::StateChoice choice = pipeline::parse_state_choice(in_options.state_text);
        if (choice.index)
          index = pipeline::saved_state_index(compress, *choice.index);
        else
          phi = *choice.phi;
      }
      std::string phic_key;
      if (!phic_input.empty()) {
        const store::Artifact phic = pipeline::read_input(options.root, phic_input);
        if (phic.provenance.stage != "find_phic" || phic.provenance.input_keys.empty() ||
            phic.provenance.input_keys[0] != in.provenance.key)
          throw pipeline::InputError("--phic must be a find_phic artifact made from the --in compress artifact");
        phi = pipeline::phic_input(phic).phi_c + dphi;
        phic_key = phic.provenance.key;
      } else if (phi_opt->count() == 0 && state_opt->count() == 0) {
        throw pipeline::InputError("give --phi, --state, or --phic with --dphi");
      }
      const std::size_t best = index ? *index : pipeline::saved_state_at(compress, phi);
      state = pipeline::compress_state(in, best);
      mu = compress.mu;
      state_phi = compress.index[best].phi;
      key = index ? pipeline::shear_key_of_saved_state(p, in.provenance.key, *index, gamma0)
            : phic_key.empty()
                ? pipeline::shear_key_at_phi(p, in.provenance.key, phi, gamma0)
                : pipeline::shear_key_at_dphi(p, in.provenance.key, phic_key, dphi, gamma0);
    }

    const protocol::ShearSpec spec = pipeline::shear_spec(p, mu, gamma0, options.threads);

    pipeline::check_out_path(options.out, key->key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key->stage, key->version, key->params, key->inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      const pipeline::ShearMeasurement m =
          pipeline::shear_and_measure(state, spec, [](std::uint64_t done, std::uint64_t total) {
            if (done % 1000000 == 0)
              std::fprintf(stderr, "[shear] step %llu of %llu\n",
                           static_cast<unsigned long long>(done),
                           static_cast<unsigned long long>(total));
          });
      store::Content out;
      pipeline::put_shear(out, m.record, m.cycles, m.loop, mu, state_phi, gamma0);
      std::fprintf(stderr, "[shear] G = %.6e, G'' = %.6e (last cycle)\n", m.reported().storage,
                   m.reported().loss);
      return out;
    });
  });
}
