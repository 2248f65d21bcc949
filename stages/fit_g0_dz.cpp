// fit_g0_dz: per mu, the fit G_lin = G0 + A (phi - phi_c)^a over the states available (SPEC §4,
// paper Eq. 8), then G0 against Z0 - Z_iso as a line G0 = c + s dZ (Fig S6), Z_iso = 3 for
// frictional disks (docs/fit-stages.md).
//
//   build/bin/fit_g0_dz --params params/smoke.yaml --in <shear>... --phic <find_phic>...
//   build/bin/fit_g0_dz --params params/smoke.yaml --set fit.g_lin_method=static
//       --phic <find_phic>... --linear <linear>...

#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/runs/G0DzFit.h"
#include "products/Registry.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{
      "fit_g0_dz: per mu, G_lin of each state (G extrapolated to gamma0 -> 0 from its "
      "fit.lin_points smallest amplitudes >= fit.gamma0_min; with fit.g_lin_method = static "
      "G_static from the --linear artifacts, at phi_c + each of " + pipeline::kG0StaticDphiKey +
      " of every sample, and "
      "no shears needed) against phi - phi_c (phi_c of the state's own find_phic, else the mean "
      "at that mu), fitted as G_lin = G0 + A (phi - "
      "phi_c)^a (at least 4 states per mu); then G0 = c + s (Z0 - Z_iso) (weighted by G0's errors) over "
      "the mu > 0 (Z_iso = 3, Z0 the mean over the find_phic artifacts of that mu). Stores the "
      "tables per_mu and g_lin and fit/line (slope, intercept, R^2); prints the artifact path.",
      "fit_g0_dz"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::vector<std::string> shear_inputs, phic_inputs, linear_inputs;
  pipeline::add_fit_input_options(app, shear_inputs, phic_inputs, linear_inputs);

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const bool by_static = pipeline::static_g_lin(p);
    const pipeline::FitInputs inputs = pipeline::read_fit_inputs(
        options.root, shear_inputs, phic_inputs, linear_inputs, !by_static);
    const pipeline::RunKey key = pipeline::fit_g0_dz_key(p, inputs.shear_keys(),
                                                         inputs.phic_keys(), inputs.linear_keys());
    const std::vector<pipeline::Sweep> sweeps = pipeline::g0_dz_sweeps(inputs, p);

    const pipeline::G0DzStates states = pipeline::group_g0_states(sweeps, inputs);

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      const pipeline::G0DzFit fit = pipeline::fit_g0_dz(sweeps, states);
      store::Content out;
      pipeline::put_g0(out, fit.per_mu, fit.line, inputs, sweeps, states.used);
      return out;
    });
  });
}
