#include "pipeline/runs/ScalingCollapse.h"

#include <cmath>
#include <cstdio>

#include "analysis/Format.h"
#include "pipeline/cli/InputError.h"

namespace fj::pipeline {

using analysis::fmt_g;
using Reason = ScalingReason;

ScalingCandidates scaling_candidates(const std::vector<Sweep>& sweeps, const FitInputs& inputs) {
  // The candidate points: every mu > 0 shear; its sweep gives phi_c and G_lin.
  ScalingCandidates out;
  auto& [rows, points, point_row, averaged_mu] = out;  // by reference
  for (std::size_t w = 0; w < sweeps.size(); ++w) {
    const Sweep& sw = sweeps[w];
    if (sw.mu == 0.0) continue;
    require_phi_c(sw, inputs);
    if (!sw.phi_c_own) averaged_mu.insert(sw.mu);
    for (std::size_t k : sw.shears) {
      const ShearInput& s = inputs.shears[k];
      ScalingCandidate row{k, w, Reason::kUsed, frictionless_g(inputs, s.phi, s.gamma0)};
      if (!sw.has_g_lin)
        row.reason = Reason::kNoGLin;
      else if (!(sw.dphi() > 0.0))
        row.reason = Reason::kNotAbovePhiC;
      else if (!(s.g > 0.0) || !(sw.g_lin.g_lin > 0.0))
        row.reason = Reason::kNonPositiveG;
      if (row.reason == Reason::kUsed) {
        points.push_back({s.mu, sw.dphi(), s.gamma0, s.g, sw.g_lin.g_lin, row.g_frictionless, 0.0});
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
    for (const ScalingCandidate& r : rows) ++counts[static_cast<int>(r.reason)];
    throw InputError(
        "fit_scaling needs at least 5 points with G_lin, phi > phi_c and G > 0; the mu > 0 "
        "shears give " +
        std::to_string(points.size()) + " (of " + std::to_string(rows.size()) +
        "; without G_lin " + std::to_string(counts[static_cast<int>(Reason::kNoGLin)]) + ", phi <= phi_c " +
        std::to_string(counts[static_cast<int>(Reason::kNotAbovePhiC)]) + ", G <= 0 " +
        std::to_string(counts[static_cast<int>(Reason::kNonPositiveG)]) + ")");
  }
  return out;
}

ScalingCollapse fit_scaling_collapse(const std::vector<Sweep>& sweeps, const FitInputs& inputs,
                                     const ScalingCandidates& candidates,
                                     const analysis::ScalingFitOptions& fit_options) {
  std::vector<ScalingCandidate> rows = candidates.rows;
  const auto& points = candidates.points;
  const auto& point_row = candidates.point_row;
  std::vector<double> phi_c_error;
  for (std::size_t r : point_row) phi_c_error.push_back(sweeps[rows[r].sweep].phi_c_error);
  analysis::ScalingFitWithPhiC with = analysis::fit_scaling_with_phi_c(points, phi_c_error, fit_options);
  const analysis::ScalingFitResult& fit = with.fit;
  for (const auto& e : fit.excluded) rows[point_row[e.index]].reason = Reason::kSecondPlateau;
  std::fprintf(stderr,
               "[fit_scaling] %zu points, %zu used: b1 = %.4f +- %.4f, b2 = %.4f +- "
               "%.4f, A0 = %.4f +- %.4f, c = A1 = %.4f +- %.4f%s\n",
               rows.size(), fit.used.size(), fit.params.b1, fit.std_errors.b1, fit.params.b2,
               fit.std_errors.b2, fit.params.a0, fit.std_errors.a0, fit.params.a1,
               fit.std_errors.a1, fit.converged ? "" : " (NOT CONVERGED)");
  if (!fit.converged) std::fprintf(stderr, "[fit_scaling] %s\n", fit.message.c_str());

  // Every mu > 0 shear, for Fig 4: x and F with the fitted b1, b2, A0, A1.
  std::vector<ScalingRow> table;
  for (const ScalingCandidate& row : rows) {
    const ShearInput& s = inputs.shears[row.shear];
    const Sweep& sw = sweeps[row.sweep];
    const double g_lin = sw.has_g_lin ? sw.g_lin.g_lin : NAN;
    const double x = sw.dphi() > 0.0
                         ? analysis::scaling_variable({s.mu, sw.dphi(), s.gamma0}, fit.params)
                         : NAN;
    table.push_back(
        {static_cast<double>(inputs.sample_index(s.sample)), s.mu, s.phi, sw.phi_c, sw.dphi(),
         s.gamma0, s.g, g_lin, x, s.g / g_lin,
         std::isnan(x) ? NAN : analysis::scaling_function(x, fit.params.a0, fit.params.a1),
         row.g_frictionless, row.reason == Reason::kUsed ? 1.0 : 0.0, row.reason});
  }
  return {std::move(with.fit), with.phi_c_errors, table};
}

}  // namespace fj::pipeline
