// shear: oscillatory shear of a saved state (SPEC §4): gamma(t) = gamma0 (1 - cos omega t) for
// a number of cycles; stores sigma(t), G and G'' per cycle, the last cycle's stress-strain loop,
// Z and the sliding fraction.
//
//   build/bin/shear --params params/smoke.yaml --in <compress key or file> --phi 0.86 --gamma0 1e-6

#include <cmath>
#include <cstdio>

#include "analysis/Moduli.h"
#include "pipeline/CompressArtifact.h"
#include "pipeline/NumberOption.h"
#include "pipeline/PhicArtifact.h"
#include "pipeline/ShearArtifact.h"
#include "pipeline/ShearSettings.h"
#include "pipeline/StageCli.h"
#include "pipeline/StageKeys.h"
#include "protocol/ShearRun.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"shear: oscillatory shear gamma(t) = gamma0 (1 - cos omega t) of the relaxed "
               "state at phi from a compress artifact; stores sigma(t), G and G'' per cycle, the "
               "last cycle's loop, Z and the sliding fraction. Prints the artifact path.", "shear"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::string input, phic_input;
  double phi = 0.0, dphi = 0.0, gamma0 = 0.0;
  app.add_option("--in", input, "a compress artifact: file or key")->required();
  auto* phi_opt = app.add_option("--phi", phi, "packing fraction of the saved state to shear")
                      ->check(pipeline::real_in(pipeline::range_of("compress.phi_max")));
  auto* phic_opt = app.add_option("--phic", phic_input,
                                  "a find_phic artifact of the same compression: shear at its "
                                  "phi_c + --dphi instead of at --phi");
  auto* dphi_opt = app.add_option("--dphi", dphi, "phi - phi_c, with --phic (as figures.*.dphi)")
                       ->check(pipeline::real_in(pipeline::range_of("figures.fig4.dphi")));
  phi_opt->excludes(phic_opt);
  phic_opt->needs(dphi_opt);
  dphi_opt->needs(phic_opt);
  app.add_option("--gamma0", gamma0, "strain amplitude (as figures.*.gamma0)")
      ->required()
      ->check(pipeline::real_in(pipeline::range_of("find_phic.gamma0")));

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "compress")
      throw pipeline::InputError("--in must be a compress artifact, not " + in.provenance.stage);
    const pipeline::CompressInput compress = pipeline::compress_input(in);
    std::string phic_key;
    if (!phic_input.empty()) {
      const store::Artifact phic = pipeline::read_input(options.root, phic_input);
      if (phic.provenance.stage != "find_phic" || phic.provenance.input_keys.empty() ||
          phic.provenance.input_keys[0] != in.provenance.key)
        throw pipeline::InputError("--phic must be a find_phic artifact made from the --in compress artifact");
      phi = pipeline::phic_input(phic).phi_c + dphi;
      phic_key = phic.provenance.key;
    } else if (phi_opt->count() == 0) {
      throw pipeline::InputError("give --phi, or --phic with --dphi");
    }
    // The saved state nearest to phi, which must be within 1e-9.
    const std::size_t best = compress.index.empty() ? 0 : compress.nearest(phi);
    if (compress.index.empty() || std::fabs(compress.index[best].phi - phi) > 1e-9) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "the compress artifact has no state at phi = %.6g (nearest %.6g)",
                    phi, compress.index.empty() ? 0.0 : compress.index[best].phi);
      throw pipeline::InputError(msg);
    }
    const dem::SystemState state = pipeline::compress_state(in, best);
    const double mu = compress.mu;

    // The key holds the question as asked: --phi, or the find_phic artifact and --dphi.
    const pipeline::RunKey key =
        phic_key.empty() ? pipeline::shear_key_at_phi(p, in.provenance.key, phi, gamma0)
                         : pipeline::shear_key_at_dphi(p, in.provenance.key, phic_key, dphi, gamma0);

    const protocol::ShearSpec spec = pipeline::shear_spec(p, mu, gamma0, options.threads);

    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, [&] {
      const protocol::ShearRecord r = protocol::shear(state, spec, [](std::uint64_t done, std::uint64_t total) {
        if (done % 1000000 == 0)
          std::fprintf(stderr, "[shear] step %llu of %llu\n", static_cast<unsigned long long>(done),
                       static_cast<unsigned long long>(total));
      });
      const analysis::OscillatoryShear shear{gamma0, spec.omega, 0.0};
      const auto cycles = analysis::moduli_per_cycle(r.time, r.shear_stress, shear);
      const auto loop = analysis::stress_strain_loop(r.time, r.shear_stress, shear);

      store::Content out;
      pipeline::put_shear(out, r, cycles, loop, mu, compress.index[best].phi, gamma0);
      std::fprintf(stderr, "[shear] G = %.6e, G'' = %.6e (last cycle)\n", cycles.back().storage,
                   cycles.back().loss);
      return out;
    });
  });
}
