// compress: from a generated state, with friction mu, compress by Delta phi and relax at each
// step; saves the relaxed states of the save grid in one artifact (SPEC §4).
//
//   build/bin/compress --params params/smoke.yaml --in <generate key or file> --mu 0.01

#include <cmath>
#include <cstdio>
#include <set>

#include "dem/Observables.h"
#include "pipeline/StageCli.h"
#include "protocol/Compress.h"
#include "protocol/Progress.h"
#include "store/StateIO.h"
#include "store/Table.h"

using namespace fj;

// The save grid: every save_coarse in phi from phi_I, every step in [lo, hi], and phi_max.
std::vector<double> save_grid(double phi_i, const params::Params& p) {
  const double dphi = p.real("compress.delta_phi"), phi_max = p.real("compress.phi_max");
  const auto& fine = p.reals("compress.save_fine");
  if (fine.size() != 2 || !(fine[0] <= fine[1]))
    throw params::ParamError("compress.save_fine must be [lo, hi] with lo <= hi");
  if (!(phi_max > phi_i)) throw params::ParamError("compress.phi_max must exceed generate.phi_I");
  const long last = std::lround((phi_max - phi_i) / dphi);
  const long coarse = std::max(1L, std::lround(p.real("compress.save_coarse") / dphi));
  std::vector<double> grid;
  for (long k = 0; k <= last; ++k) {
    const double phi = phi_i + static_cast<double>(k) * dphi;
    if (k % coarse == 0 || k == last || (phi >= fine[0] - 1e-12 && phi <= fine[1] + 1e-12))
      grid.push_back(phi);
  }
  return grid;
}

int main(int argc, char** argv) {
  CLI::App app{"compress: from a generated state, with friction mu on, repeat (scale L and "
               "positions by sqrt(phi_n/phi_n+1), relax for at least t_relax_min and until "
               "T < T_th) up to phi_max. Writes one artifact holding the relaxed state at every "
               "phi of the save grid; prints its path.", "compress"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::string input;
  double mu = 0.0;
  app.add_option("--in", input, "the generated state: artifact file or key")->required();
  app.add_option("--mu", mu, "friction coefficient")->required()->check(CLI::NonNegativeNumber);

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = params::Params::load(options.params_file, options.sets);
    const store::Artifact in = pipeline::read_input(options.root, input);
    if (in.provenance.stage != "generate")
      throw pipeline::InputError("--in must be a generate artifact, not " + in.provenance.stage);
    const dem::SystemState start = store::get_state(in.content);
    const std::vector<double> grid = save_grid(start.packing_fraction(), p);

    YAML::Node key = p.resolved({"compress.delta_phi", "compress.phi_max", "compress.save_coarse",
                                 "compress.save_fine", "relax.T_th", "relax.t_relax_min",
                                 "integrator.dt", "model.kn", "model.kt", "model.eta_n",
                                 "model.eta_t", "model.tangential_rule"});
    key["compress"]["mu"] = params::real_value(mu);

    protocol::CompressSpec spec;
    spec.law = pipeline::contact_law(p, mu);
    spec.delta_phi = p.real("compress.delta_phi");
    spec.save = grid;
    spec.integrator = pipeline::integrator(p, options);
    spec.relax.temperature_threshold = p.real("relax.T_th");
    spec.relax.min_time = p.real("relax.t_relax_min");
    spec.relax.max_steps = static_cast<std::uint64_t>(p.integer("relax.max_steps"));

    store::StageRun run(options.root, "compress", 1, key, {in.provenance.key},
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, [&] {
      store::Content out;
      store::Table index({"phi", "z", "z_raw", "pressure"});
      const double phi0 = start.packing_fraction(), phi_end = grid.back();
      protocol::Progress progress("compress", phi_end - phi0);
      int saved = 0;
      protocol::compress(
          start, spec,
          [&](double phi, const dem::SystemState& s) {
            const dem::Coordination z = dem::coordination(s, mu > 0.0);
            dem::Simulation probe(s, spec.law, dem::ShearProtocol{}, spec.integrator);
            const double pressure = dem::stress(probe.measure(), s.box.L).pressure();
            index.add_row({phi, z.without_rattlers, z.raw, pressure});
            store::put_state(out, s, "states/" + std::to_string(saved++) + "/");
          },
          [&](double phi) {
            char detail[64];
            std::snprintf(detail, sizeof detail, "phi = %.5f", phi);
            progress.update(phi - phi0, detail);
          });
      store::put_table(out, "states/index", index);
      return out;
    });
  });
}
