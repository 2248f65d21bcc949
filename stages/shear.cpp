// shear: oscillatory shear of a saved state (SPEC §4): gamma(t) = gamma0 (1 - cos omega t) for
// a number of cycles; stores sigma(t), G and G'' per cycle, the last cycle's stress-strain loop,
// Z and the sliding fraction.
//
//   build/bin/shear --params params/smoke.yaml --in <compress key or file> --phi 0.86 --gamma0 1e-6

#include <cmath>
#include <cstdio>

#include "analysis/Moduli.h"
#include "pipeline/ShearSettings.h"
#include "pipeline/StageCli.h"
#include "pipeline/StageKeys.h"
#include "protocol/ShearRun.h"
#include "store/FitResult.h"
#include "store/StateIO.h"
#include "store/Table.h"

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
  auto* phi_opt = app.add_option("--phi", phi, "packing fraction of the saved state to shear");
  auto* phic_opt = app.add_option("--phic", phic_input,
                                  "a find_phic artifact of the same compression: shear at its "
                                  "phi_c + --dphi instead of at --phi");
  auto* dphi_opt = app.add_option("--dphi", dphi, "phi - phi_c, with --phic");
  phi_opt->excludes(phic_opt);
  phic_opt->needs(dphi_opt);
  dphi_opt->needs(phic_opt);
  app.add_option("--gamma0", gamma0, "strain amplitude")->required()->check(CLI::PositiveNumber);

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "compress")
      throw pipeline::InputError("--in must be a compress artifact, not " + in.provenance.stage);
    std::string phic_key;
    if (!phic_input.empty()) {
      const store::Artifact phic = pipeline::read_input(options.root, phic_input);
      if (phic.provenance.stage != "find_phic" || phic.provenance.input_keys.empty() ||
          phic.provenance.input_keys[0] != in.provenance.key)
        throw pipeline::InputError("--phic must be a find_phic artifact made from the --in compress artifact");
      phi = store::get_fit(phic.content, "fit/scalars").at("phi_c").value + dphi;
      phic_key = phic.provenance.key;
    } else if (phi_opt->count() == 0) {
      throw pipeline::InputError("give --phi, or --phic with --dphi");
    }
    // The saved state nearest to phi, which must be within 1e-9.
    const store::Table index = store::get_table(in.content, "states/index");
    const auto& phis = index.column("phi");
    std::size_t best = 0;
    for (std::size_t k = 1; k < phis.size(); ++k)
      if (std::fabs(phis[k] - phi) < std::fabs(phis[best] - phi)) best = k;
    if (phis.empty() || std::fabs(phis[best] - phi) > 1e-9) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "the compress artifact has no state at phi = %.6g (nearest %.6g)",
                    phi, phis.empty() ? 0.0 : phis[best]);
      throw pipeline::InputError(msg);
    }
    const dem::SystemState state = store::get_state(in.content, "states/" + std::to_string(best) + "/");
    const YAML::Node compress_params = YAML::Load(in.provenance.parameters);
    const double mu = compress_params["compress"]["mu"].as<double>();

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
      store::Table series({"time", "strain", "shear_stress", "pressure", "sliding_fraction"});
      for (std::size_t k = 0; k < r.time.size(); ++k)
        series.add_row({r.time[k], r.strain[k], r.shear_stress[k], r.pressure[k], r.sliding_fraction[k]});
      store::put_table(out, "observables/shear", series);
      store::Table per_cycle({"cycle", "G", "G_loss", "Z", "Z_raw"});
      for (std::size_t c = 0; c < cycles.size(); ++c)
        per_cycle.add_row({static_cast<double>(cycles[c].cycle), cycles[c].storage, cycles[c].loss,
                           c < r.z.size() ? r.z[c] : NAN, c < r.z_raw.size() ? r.z_raw[c] : NAN});
      store::put_table(out, "observables/cycles", per_cycle);
      store::Table loop_table({"strain", "stress_change"});
      for (std::size_t k = 0; k < loop.gamma.size(); ++k) loop_table.add_row({loop.gamma[k], loop.dsigma[k]});
      store::put_table(out, "observables/loop", loop_table);
      if (cycles.empty()) throw std::runtime_error("shear: no complete cycle recorded");
      store::FitResult moduli;
      moduli.add("G", cycles.back().storage, 0.0);
      moduli.add("G_loss", cycles.back().loss, 0.0);
      moduli.add("mu", mu, 0.0);
      moduli.add("phi", phis[best], 0.0);
      moduli.add("gamma0", gamma0, 0.0);
      store::put_fit(out, "results/moduli", moduli);
      store::put_state(out, r.final_state, "final/");
      std::fprintf(stderr, "[shear] G = %.6e, G'' = %.6e (last cycle)\n", cycles.back().storage,
                   cycles.back().loss);
      return out;
    });
  });
}
