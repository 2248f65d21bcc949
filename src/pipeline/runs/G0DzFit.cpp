#include "pipeline/runs/G0DzFit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/Format.h"
#include "analysis/G0Fit.h"
#include "pipeline/cli/InputError.h"
#include "pipeline/cli/StageKeys.h"

namespace fj::pipeline {

namespace {

using analysis::fmt_g;

constexpr double kZIsoFrictional = 3.0;  // SPEC §4; the line uses mu > 0 only
constexpr std::size_t kMinPoints = 4;    // fit_g0: 3 parameters and dof >= 1

// G_lin = G0 + A dphi^a, weighted by the G_lin errors when every one is known (the static G_lin
// has none: unweighted, errors from the residuals), with phi_c's error propagated
// (analysis::fit_g0_with_phi_c).
struct MuG0Fit {
  analysis::G0FitWithPhiC result;
  bool weighted = false;
};

MuG0Fit fit_with_phi_c(const std::vector<Sweep>& sweeps, const std::vector<std::size_t>& used) {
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

std::vector<Sweep> g0_dz_sweeps(const FitInputs& inputs, const params::Params& p) {
  if (static_g_lin(p) && inputs.shears.empty()) return static_sweeps(inputs, p.reals(kG0StaticDphiKey));
  return make_sweeps(inputs, linear_limit_options(p));
}

G0DzStates group_g0_states(const std::vector<Sweep>& sweeps, const FitInputs& inputs) {
  G0DzStates out;
  out.used.assign(sweeps.size(), 0.0);
  for (std::size_t w = 0; w < sweeps.size(); ++w) {
    const Sweep& sw = sweeps[w];
    require_phi_c(sw, inputs);
    G0MuStates& g = out.by_mu[sw.mu];
    if (sw.has_g_lin && sw.dphi() > 0.0) {
      g.sweeps.push_back(w);
      out.used[w] = 1.0;
    }
  }
  for (const auto& f : inputs.phic) {
    const auto it = out.by_mu.find(f.mu);
    if (it == out.by_mu.end()) continue;  // a find_phic without shears: not needed
    it->second.phi_c_sum += f.phi_c;
    it->second.z0.push_back(f.z0);
    it->second.z0_raw_sum += f.z0_raw;
    ++it->second.samples;
  }
  std::size_t fittable = 0;
  std::string counts;
  for (const auto& [mu, g] : out.by_mu) {
    if (mu > 0.0 && g.sweeps.size() >= kMinPoints) ++fittable;
    counts += (counts.empty() ? "" : ", ") +
              ("mu = " + fmt_g(mu) + ": " + std::to_string(g.sweeps.size()));
  }
  // One mu gives its G0 and a; the line G0 = s (Z0 - 3) then stays NaN (stored, not fatal).
  if (fittable < 1)
    throw InputError("fit_g0_dz needs a value of mu > 0 with at least 4 states that have a G_lin "
                     "and phi > phi_c; states per mu: " + counts);
  return out;
}

G0DzFit fit_g0_dz(const std::vector<Sweep>& sweeps, const G0DzStates& states) {
  // Errors of G0, A, a include phi_c's (its part also alone, *_phi_c); Z0_error is the
  // standard error over samples.
  std::vector<G0MuRow> per_mu;
  std::vector<double> dz, g0, g0_error;
  for (const auto& [mu, g] : states.by_mu) {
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
  return {per_mu, line};
}

}  // namespace fj::pipeline
