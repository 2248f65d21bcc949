// fit_scaling: the scaling collapse of SPEC §4 (paper Eq. 3): G_lin(mu, phi) by extrapolation to
// gamma0 -> 0 of each amplitude sweep, then the Levenberg-Marquardt fit of
// G / G_lin = F(x) = 1 / (1 + exp(A0 + A1 ln x)), x = gamma0 / (mu^b1 (phi - phi_c)^b2),
// for b1, b2, A0, A1 (= c), excluding the second plateau (docs/fit-stages.md).
//
//   build/bin/fit_scaling --params params/smoke.yaml --in <shear>... --phic <find_phic>...

#include "analysis/ScalingFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/cli/ScalingFitSettings.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/runs/ScalingCollapse.h"
#include "products/Registry.h"

using namespace fj;

int main(int argc, char** argv) {
  CLI::App app{
      "fit_scaling: the scaling fit of SPEC §4. Groups the shear artifacts by state (compress "
      "artifact and phi); G_lin of each state is G extrapolated to gamma0 -> 0 from its "
      "fit.lin_points smallest amplitudes >= fit.gamma0_min, or with fit.g_lin_method = static "
      "G_static of the state from the --linear artifact of its compression; phi_c from the find_phic artifact "
      "of the same compress artifact, else the mean phi_c of the find_phic artifacts at that mu. "
      "Fits G/G_lin = 1/(1 + exp(A0 + A1 ln x)), x = gamma0/(mu^b1 (phi - phi_c)^b2), over the "
      "mu > 0 shears; mu = 0 shears at the same phi and gamma0 serve as the frictionless "
      "reference of the second-plateau exclusion (fit.plateau_rtol, fit.max_frictionless_ratio). "
      "Stores fit/scaling (b1, b2, A0, A1 = c with standard errors, chi2, dof, converged), the "
      "tables points and g_lin; prints the artifact path.",
      "fit_scaling"};
  pipeline::StageOptions options;
  pipeline::add_common_options(app, options);
  std::vector<std::string> shear_inputs, phic_inputs, linear_inputs;
  pipeline::add_fit_input_options(app, shear_inputs, phic_inputs, linear_inputs);

  return pipeline::stage_main(app, argc, argv, [&] {
    const params::Params p = pipeline::load_params(options, products::pipeline_schema());
    const pipeline::FitInputs inputs =
        pipeline::read_fit_inputs(options.root, shear_inputs, phic_inputs, linear_inputs);
    const pipeline::RunKey key = pipeline::fit_scaling_key(p, inputs.shear_keys(),
                                                           inputs.phic_keys(), inputs.linear_keys());
    const std::vector<pipeline::Sweep> sweeps =
        pipeline::make_sweeps(inputs, pipeline::linear_limit_options(p));

    const pipeline::ScalingCandidates candidates = pipeline::scaling_candidates(sweeps, inputs);

    const analysis::ScalingFitOptions fit_options = pipeline::scaling_fit_options(p);

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      const pipeline::ScalingCollapse c =
          pipeline::fit_scaling_collapse(sweeps, inputs, candidates, fit_options);
      store::Content out;
      pipeline::put_scaling(out, c.fit, c.phi_c_errors, candidates.averaged_mu.size(), c.table, inputs,
                            sweeps);
      return out;
    });
  });
}
