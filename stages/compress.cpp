// compress: from a generated state, with friction mu, compress by Delta phi and relax at each
// step (the cold rule, or the rule of rest: docs/rest.md); saves the relaxed states of the save
// grid in one artifact (SPEC §4).
//
//   build/bin/compress --params params/smoke.yaml --in <generate key or file> --mu 0.01

#include <cmath>
#include <cstdio>
#include <set>

#include "dem/Observables.h"
#include "pipeline/CompressArtifact.h"
#include "pipeline/GenerateArtifact.h"
#include "pipeline/NumberOption.h"
#include "pipeline/OutPath.h"
#include "pipeline/StageCli.h"
#include "pipeline/StageKeys.h"
#include "protocol/Compress.h"
#include "protocol/Progress.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{"compress: from a generated state, with friction mu on, repeat (scale L and "
               "positions by sqrt(phi_n/phi_n+1), relax for at least t_relax_min and until "
               "T < T_th, and with relax.rule = rest until the static forces balance or the "
               "state unjams, docs/rest.md) up to phi_max. Writes one artifact holding the "
               "relaxed state at every phi of the save grid, with its rest test in the index; "
               "prints its path.", "compress"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::string input;
  double mu = 0.0;
  app.add_option("--in", input, "the generated state: artifact file or key")->required();
  app.add_option("--mu", mu, "friction coefficient (one of compress.mu)")
      ->required()
      ->check(pipeline::real_in(pipeline::range_of("compress.mu")));

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "generate")
      throw pipeline::InputError("--in must be a generate artifact, not " + in.provenance.stage);
    const dem::SystemState start = pipeline::generated_state(in);
    const std::vector<double> grid = pipeline::save_grid(start.packing_fraction(), p);

    const pipeline::RunKey key = pipeline::compress_key(p, mu, in.provenance.key);

    protocol::CompressSpec spec;
    spec.law = pipeline::contact_law(p, mu);
    spec.delta_phi = p.real("compress.delta_phi");
    spec.save = grid;
    spec.integrator = pipeline::integrator(p, options);
    spec.relax.temperature_threshold = p.real("relax.T_th");
    spec.relax.min_time = p.real("relax.t_relax_min");
    spec.relax.max_steps = static_cast<std::uint64_t>(p.integer("relax.max_steps"));
    if (p.text("relax.rule") == "rest") {  // docs/rest.md
      spec.relax.mechanical_rest = true;
      spec.relax.force_tolerance = p.real("relax.force_tol");
      spec.relax.pressure_floor = p.real("relax.P_floor");
      spec.relax.check_interval = p.real("relax.t_check");
      spec.verify_time = p.real("relax.t_verify");
      spec.verify_rtol = p.real("relax.verify_rtol");
      spec.coarse_delta_phi = p.real("compress.coarse_delta_phi");
      spec.fine_above = p.real("compress.fine_above");
    }
    try {  // the schedule checked before anything is logged, named by its keys
      protocol::check_schedule(spec);
    } catch (const std::invalid_argument& e) {
      throw params::ParamError(options.params_file + ": " + e.what() +
                               " (compress.coarse_delta_phi, compress.delta_phi)");
    }

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, [&] {
      store::Content out;
      std::vector<pipeline::CompressRow> index;
      const double phi0 = start.packing_fraction(), phi_end = grid.back();
      protocol::Progress progress("compress", phi_end - phi0);
      std::size_t saved = 0;
      protocol::compress(
          start, spec,
          [&](double phi, const dem::SystemState& s, const protocol::SavedRest& rest) {
            const dem::Coordination z = dem::coordination(s, mu > 0.0);
            dem::Simulation probe(s, spec.law, dem::ShearProtocol{}, spec.integrator);
            const double pressure = dem::stress(probe.measure(), s.box.L).pressure();
            pipeline::CompressRow row{phi, z.without_rattlers, z.raw, pressure};
            row.rest_class = static_cast<double>(rest.rest_class);
            row.force_ratio = rest.rest.force_ratio;
            row.temperature = rest.rest.temperature;
            row.static_pressure = rest.rest.pressure;
            row.pressure_change = rest.pressure_change;
            row.relax_time = rest.relax_time;
            row.windows = rest.windows;
            index.push_back(row);
            pipeline::put_compress_state(out, saved++, s);
          },
          [&](double phi) {
            char detail[64];
            std::snprintf(detail, sizeof detail, "phi = %.5f", phi);
            progress.update(phi - phi0, detail);
          });
      pipeline::put_compress_index(out, index);
      return out;
    });
  });
}
