// fit_g0_dz: per mu, the fit G_lin = G0 + A (phi - phi_c)^a over the states available (SPEC §4,
// paper Eq. 8), then G0 against Z0 - Z_iso as a line G0 = c + s dZ (Fig S6), Z_iso = 3 for
// frictional disks (docs/fit-stages.md).
//
//   build/bin/fit_g0_dz --params params/smoke.yaml --in <shear>... --phic <find_phic>...
//   build/bin/fit_g0_dz --params params/smoke.yaml --set fit.g_lin_method=static
//       --phic <find_phic>... --linear <linear>...

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/Format.h"
#include "analysis/G0Fit.h"
#include "analysis/LineFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/paths/OutPath.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"

using namespace fj;

namespace {

using fj::analysis::fmt_g;

constexpr double kZIsoFrictional = 3.0;  // SPEC §4; the line uses mu > 0 only
constexpr std::size_t kMinPoints = 4;    // fit_g0: 3 parameters and dof >= 1

struct MuGroup {
  std::vector<std::size_t> sweeps;  // with G_lin and phi > phi_c
  double phi_c_sum = 0.0, z0_raw_sum = 0.0;
  std::vector<double> z0;   // one per find_phic artifact at this mu
  std::size_t samples = 0;  // find_phic artifacts at this mu
};

// G_lin = G0 + A dphi^a, weighted by the G_lin errors when every one is known (the static G_lin
// has none: unweighted, errors from the residuals), with phi_c's error propagated
// (analysis::fit_g0_with_phi_c).
struct MuG0Fit {
  analysis::G0FitWithPhiC result;
  bool weighted = false;
};

MuG0Fit fit_with_phi_c(const std::vector<pipeline::Sweep>& sweeps,
                             const std::vector<std::size_t>& used) {
  std::vector<double> dphi, g_lin, errors, shift;
  bool weighted = true;
  for (std::size_t w : used) {
    dphi.push_back(sweeps[w].dphi());
    g_lin.push_back(sweeps[w].g_lin.g_lin);
    errors.push_back(sweeps[w].g_lin.uncertainty);
    shift.push_back(sweeps[w].phi_c_error);
    weighted = weighted && std::isfinite(errors.back()) && errors.back() > 0.0;
  }
  if (!weighted) errors.clear();
  return {analysis::fit_g0_with_phi_c(dphi, g_lin, errors, shift), weighted};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fit_g0_dz: per mu, G_lin of each state (G extrapolated to gamma0 -> 0 from its "
      "fit.lin_points smallest amplitudes >= fit.gamma0_min; with fit.g_lin_method = static "
      "G_static from the --linear artifacts, at phi_c + figures.fig5.dphi of every sample, and "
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
    const params::Params p = pipeline::load_params(options);
    const bool by_static = pipeline::static_g_lin(p);
    const pipeline::FitInputs inputs = pipeline::read_fit_inputs(
        options.root, shear_inputs, phic_inputs, linear_inputs, !by_static);
    const pipeline::RunKey key = pipeline::fit_g0_dz_key(p, inputs.shear_keys(),
                                                         inputs.phic_keys(), inputs.linear_keys());
    // Static: the states at phi_c + figures.fig5.dphi of every sample, no shears needed.
    const std::vector<pipeline::Sweep> sweeps =
        by_static && inputs.shears.empty()
            ? pipeline::static_sweeps(inputs, p.reals("figures.fig5.dphi"))
            : pipeline::make_sweeps(inputs, pipeline::linear_limit_options(p));

    std::map<double, MuGroup> groups;
    std::vector<double> used(sweeps.size(), 0.0);
    for (std::size_t w = 0; w < sweeps.size(); ++w) {
      const pipeline::Sweep& sw = sweeps[w];
      if (!sw.has_phi_c)
        throw pipeline::InputError("no find_phic artifact with mu = " + fmt_g(sw.mu) +
                                   " among --phic, needed by " +
                                   inputs.shears[sw.shears.front()].file.string());
      MuGroup& g = groups[sw.mu];
      if (sw.has_g_lin && sw.dphi() > 0.0) {
        g.sweeps.push_back(w);
        used[w] = 1.0;
      }
    }
    for (const auto& f : inputs.phic) {
      const auto it = groups.find(f.mu);
      if (it == groups.end()) continue;  // a find_phic without shears: not needed
      it->second.phi_c_sum += f.phi_c;
      it->second.z0.push_back(f.z0);
      it->second.z0_raw_sum += f.z0_raw;
      ++it->second.samples;
    }
    std::size_t fittable = 0;
    std::string counts;
    for (const auto& [mu, g] : groups) {
      if (mu > 0.0 && g.sweeps.size() >= kMinPoints) ++fittable;
      counts += (counts.empty() ? "" : ", ") +
                ("mu = " + fmt_g(mu) + ": " + std::to_string(g.sweeps.size()));
    }
    // One mu gives its G0 and a; the line G0 = s (Z0 - 3) then stays NaN (stored, not fatal).
    if (fittable < 1)
      throw pipeline::InputError(
          "fit_g0_dz needs a value of mu > 0 with at least 4 states that have a G_lin and "
          "phi > phi_c; states per mu: " +
          counts);

    pipeline::check_out_path(options.out, key.key(), options.root);  // before anything is logged
    store::StageRun run(options.root, key.stage, key.version, key.params, key.inputs,
                        pipeline::execution(options));
    return pipeline::finish_stage(run, options, p, [&] {
      // Errors of G0, A, a include phi_c's (its part also alone, *_phi_c); Z0_error is the
      // standard error over samples.
      std::vector<pipeline::G0MuRow> per_mu;
      std::vector<double> dz, g0, g0_error;
      for (const auto& [mu, g] : groups) {
        const double n = static_cast<double>(g.samples);
        double z0 = 0.0, ss = 0.0;
        for (double v : g.z0) z0 += v / n;
        for (double v : g.z0) ss += (v - z0) * (v - z0);
        const double z0_error = g.samples > 1 ? std::sqrt(ss / (n - 1.0) / n) : NAN;
        // The frictionless Z_iso = 4 is recorded, but the line is over mu > 0 (SPEC §4).
        const double z_iso = mu > 0.0 ? kZIsoFrictional : 4.0;
        MuG0Fit with;
        analysis::G0FitResult& fit = with.result.fit;
        bool fitted = false;
        if (g.sweeps.size() >= kMinPoints) {
          with = fit_with_phi_c(sweeps, g.sweeps);
          fit.g0_error = std::hypot(fit.g0_error, with.result.g0_phi_c);
          fit.exponent_error = std::hypot(fit.exponent_error, with.result.exponent_phi_c);
          fit.amplitude_error = std::hypot(fit.amplitude_error, with.result.amplitude_phi_c);
          fitted = true;
          std::fprintf(stderr,
                       "[fit_g0_dz] mu = %s: %zu states, G0 = %.4e +- %.1e, A = %.4e, "
                       "a = %.4f +- %.4f%s\n",
                       fmt_g(mu).c_str(), g.sweeps.size(), fit.g0, fit.g0_error, fit.amplitude,
                       fit.exponent, fit.exponent_error,
                       fit.converged ? "" : (" (NOT CONVERGED: " + fit.message + ")").c_str());
        } else {
          std::fprintf(stderr, "[fit_g0_dz] mu = %s: only %zu states, no fit\n", fmt_g(mu).c_str(),
                       g.sweeps.size());
        }
        const bool in_line = fitted && fit.converged && mu > 0.0;
        if (in_line) {
          dz.push_back(z0 - z_iso);
          g0.push_back(fit.g0);
          g0_error.push_back(fit.g0_error);
        }
        per_mu.push_back({mu, static_cast<double>(g.sweeps.size()), n, g.phi_c_sum / n, z0,
                          g.z0_raw_sum / n, z_iso, z0 - z_iso, fitted ? fit.g0 : NAN,
                          fitted ? fit.g0_error : NAN, fitted ? fit.amplitude : NAN,
                          fitted ? fit.amplitude_error : NAN, fitted ? fit.exponent : NAN,
                          fitted ? fit.exponent_error : NAN, fitted ? fit.chi2 : NAN,
                          fitted ? static_cast<double>(fit.dof) : NAN,
                          fitted && fit.converged ? 1.0 : 0.0, in_line ? 1.0 : 0.0, z0_error,
                          fitted ? with.result.g0_phi_c : NAN, fitted ? with.result.exponent_phi_c : NAN,
                          fitted ? (with.weighted ? 1.0 : 0.0) : NAN});
      }
      // Too few converged G0 is a result, not a crash: the line is stored as NaN with n, so
      // that figures and the report can say "not resolved" (the per_mu table says why).
      analysis::LineFit line;
      line.slope = line.slope_error = line.intercept = line.intercept_error = NAN;
      line.r_squared = line.r_squared_centered = line.chi2 = NAN;
      line.n = dz.size();
      const bool spread = std::any_of(dz.begin(), dz.end(), [&](double v) { return v != dz.front(); });
      if (dz.size() >= 2 && spread) {
        // The line with its intercept, the one Fig S6 draws and the report judges
        // (proportional: the intercept within 0); weighted by G0's errors when all are known.
        const bool weighted = std::all_of(g0_error.begin(), g0_error.end(),
                                          [](double e) { return std::isfinite(e) && e > 0.0; });
        line = weighted ? analysis::fit_line(dz, g0, g0_error) : analysis::fit_line(dz, g0);
        std::fprintf(stderr,
                     "[fit_g0_dz] G0 = c + s (Z0 - 3): c = %.4e +- %.1e, s = %.4e +- %.1e over "
                     "%zu mu, R^2 = %.4f (centred %.4f)\n",
                     line.intercept, line.intercept_error, line.slope, line.slope_error, line.n,
                     line.r_squared, line.r_squared_centered);
      } else {
        std::fprintf(stderr,
                     "[fit_g0_dz] warning: the G0 fit converged for %zu value(s) of mu > 0%s; the "
                     "line G0 = c + s (Z0 - Z_iso) needs 2 with different Z0: stored as NaN\n",
                     dz.size(), dz.size() >= 2 ? " with one Z0" : "");
      }

      store::Content out;
      pipeline::put_g0(out, per_mu, line, inputs, sweeps, used);
      return out;
    });
  });
}
