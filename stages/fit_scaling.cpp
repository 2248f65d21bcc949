// fit_scaling: the scaling collapse of SPEC §4 (paper Eq. 3): G_lin(mu, phi) by extrapolation to
// gamma0 -> 0 of each amplitude sweep, then the Levenberg-Marquardt fit of
// G / G_lin = F(x) = 1 / (1 + exp(A0 + A1 ln x)), x = gamma0 / (mu^b1 (phi - phi_c)^b2),
// for b1, b2, A0, A1 (= c), excluding the second plateau (docs/fit-stages.md).
//
//   build/bin/fit_scaling --params params/smoke.yaml --in <shear>... --phic <find_phic>...

#include <cmath>
#include <cstdio>
#include <set>

#include "analysis/Format.h"
#include "analysis/ScalingFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"

using namespace fj;

namespace {

using fj::analysis::fmt_g;
using Reason = fj::pipeline::ScalingReason;

}  // namespace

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
    const params::Params p = pipeline::load_params(options);
    const pipeline::FitInputs inputs =
        pipeline::read_fit_inputs(options.root, shear_inputs, phic_inputs, linear_inputs);
    const pipeline::RunKey key = pipeline::fit_scaling_key(p, inputs.shear_keys(),
                                                           inputs.phic_keys(), inputs.linear_keys());
    const std::vector<pipeline::Sweep> sweeps =
        pipeline::make_sweeps(inputs, pipeline::linear_limit_options(p));

    // The candidate points: every mu > 0 shear; its sweep gives phi_c and G_lin.
    struct Row {
      std::size_t shear, sweep;
      Reason reason;
      double g_fl;
    };
    std::vector<Row> rows;
    std::vector<analysis::ScalingPoint> points;
    std::vector<std::size_t> point_row;
    std::set<double> averaged_mu;
    for (std::size_t w = 0; w < sweeps.size(); ++w) {
      const pipeline::Sweep& sw = sweeps[w];
      if (sw.mu == 0.0) continue;
      if (!sw.has_phi_c)
        throw pipeline::InputError("no find_phic artifact with mu = " + fmt_g(sw.mu) +
                                   " among --phic, needed by " +
                                   inputs.shears[sw.shears.front()].file.string());
      if (!sw.phi_c_own) averaged_mu.insert(sw.mu);
      for (std::size_t k : sw.shears) {
        const pipeline::ShearInput& s = inputs.shears[k];
        Row row{k, w, Reason::kUsed, pipeline::frictionless_g(inputs, s.phi, s.gamma0)};
        if (!sw.has_g_lin)
          row.reason = Reason::kNoGLin;
        else if (!(sw.dphi() > 0.0))
          row.reason = Reason::kNotAbovePhiC;
        else if (!(s.g > 0.0) || !(sw.g_lin.g_lin > 0.0))
          row.reason = Reason::kNonPositiveG;
        if (row.reason == Reason::kUsed) {
          points.push_back({s.mu, sw.dphi(), s.gamma0, s.g, sw.g_lin.g_lin, row.g_fl, 0.0});
          point_row.push_back(rows.size());
        }
        rows.push_back(row);
      }
    }
    for (double mu : averaged_mu)
      std::fprintf(stderr,
                   "[fit_scaling] mu = %s: no find_phic of the shears' own compress "
                   "artifact; phi_c is the mean over the find_phic artifacts at this mu\n",
                   fmt_g(mu).c_str());
    if (points.size() < 5) {
      std::size_t counts[5] = {};
      for (const Row& r : rows) ++counts[static_cast<int>(r.reason)];
      throw pipeline::InputError(
          "fit_scaling needs at least 5 points with G_lin, phi > phi_c and G > 0; the mu > 0 "
          "shears give " +
          std::to_string(points.size()) + " (of " + std::to_string(rows.size()) +
          "; without G_lin " + std::to_string(counts[static_cast<int>(Reason::kNoGLin)]) + ", phi <= phi_c " +
          std::to_string(counts[static_cast<int>(Reason::kNotAbovePhiC)]) + ", G <= 0 " +
          std::to_string(counts[static_cast<int>(Reason::kNonPositiveG)]) + ")");
    }

    analysis::ScalingFitOptions fit_options;
    fit_options.second_plateau.plateau_rtol = p.real("fit.plateau_rtol");
    fit_options.second_plateau.max_frictionless_ratio = p.real("fit.max_frictionless_ratio");

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      analysis::ScalingFitResult fit = analysis::fit_scaling(points, fit_options);
      for (const auto& e : fit.excluded) rows[point_row[e.index]].reason = Reason::kSecondPlateau;
      // phi_c's error: the fit again with every phi - phi_c moved by -/+ its state's phi_c error;
      // half the change of each parameter (all of it when one side leaves phi > phi_c) joins its
      // error in quadrature.
      std::vector<analysis::ScalingFitResult> moved;
      for (double sign : {-1.0, 1.0}) {
        std::vector<analysis::ScalingPoint> shifted = points;
        bool positive = true;
        for (std::size_t k = 0; k < shifted.size(); ++k) {
          shifted[k].dphi += sign * sweeps[rows[point_row[k]].sweep].phi_c_error;
          positive = positive && shifted[k].dphi > 0.0;
        }
        if (!positive) continue;
        const analysis::ScalingFitResult f = analysis::fit_scaling(shifted, fit_options);
        if (f.converged) moved.push_back(f);
      }
      auto phi_c_part = [&](double analysis::ScalingParams::*member) {
        if (!fit.converged || moved.empty()) return 0.0;
        const double lo = moved.front().params.*member, hi = moved.back().params.*member;
        return moved.size() == 2 ? 0.5 * std::fabs(hi - lo) : std::fabs(lo - fit.params.*member);
      };
      const analysis::ScalingParams phi_c_errors{phi_c_part(&analysis::ScalingParams::b1),
                                                 phi_c_part(&analysis::ScalingParams::b2),
                                                 phi_c_part(&analysis::ScalingParams::a0),
                                                 phi_c_part(&analysis::ScalingParams::a1)};
      fit.std_errors.b1 = std::hypot(fit.std_errors.b1, phi_c_errors.b1);
      fit.std_errors.b2 = std::hypot(fit.std_errors.b2, phi_c_errors.b2);
      fit.std_errors.a0 = std::hypot(fit.std_errors.a0, phi_c_errors.a0);
      fit.std_errors.a1 = std::hypot(fit.std_errors.a1, phi_c_errors.a1);
      std::fprintf(stderr,
                   "[fit_scaling] %zu points, %zu used: b1 = %.4f +- %.4f, b2 = %.4f +- "
                   "%.4f, A0 = %.4f +- %.4f, c = A1 = %.4f +- %.4f%s\n",
                   rows.size(), fit.used.size(), fit.params.b1, fit.std_errors.b1, fit.params.b2,
                   fit.std_errors.b2, fit.params.a0, fit.std_errors.a0, fit.params.a1,
                   fit.std_errors.a1, fit.converged ? "" : " (NOT CONVERGED)");
      if (!fit.converged) std::fprintf(stderr, "[fit_scaling] %s\n", fit.message.c_str());

      // Every mu > 0 shear, for Fig 4: x and F with the fitted b1, b2, A0, A1.
      std::vector<pipeline::ScalingRow> table;
      for (const Row& row : rows) {
        const pipeline::ShearInput& s = inputs.shears[row.shear];
        const pipeline::Sweep& sw = sweeps[row.sweep];
        const double g_lin = sw.has_g_lin ? sw.g_lin.g_lin : NAN;
        const double x = sw.dphi() > 0.0
                             ? analysis::scaling_variable({s.mu, sw.dphi(), s.gamma0}, fit.params)
                             : NAN;
        table.push_back(
            {static_cast<double>(inputs.sample_index(s.sample)), s.mu, s.phi, sw.phi_c, sw.dphi(),
             s.gamma0, s.g, g_lin, x, s.g / g_lin,
             std::isnan(x) ? NAN : analysis::scaling_function(x, fit.params.a0, fit.params.a1),
             row.g_fl, row.reason == Reason::kUsed ? 1.0 : 0.0, row.reason});
      }
      store::Content out;
      pipeline::put_scaling(out, fit, phi_c_errors, averaged_mu.size(), table, inputs, sweeps);
      return out;
    });
  });
}
