#pragma once
// G_lin(mu, phi) = lim_{gamma0 -> 0} G(gamma0, mu, phi), extrapolated from the data at
// gamma0 >= 1e-7 (SPEC §4, main text of the paper).
//
// Method (docs/analysis.md): take the n smallest amplitudes with gamma0 >= gamma0_min (default
// 3) and fit the line G = G_lin + s gamma0 by least squares. Why a line in gamma0: by the scaling
// law, G / G_lin = F(x) = 1 / (1 + e^A0 x^c) = 1 - e^A0 x^c + ..., with c ~ 1.13, so at small
// amplitudes G departs from G_lin nearly linearly in gamma0. If the slope is not significant
// (|s| <= significance * SE(s); also when all G agree exactly), the points are a plateau and
// G_lin is their mean, with the standard error of the mean: extrapolating noise would only add
// noise. The uncertainty of the linear fit is the standard error of its intercept from the
// residuals (dof = n - 2).

#include <cstddef>
#include <span>
#include <vector>

namespace fj::analysis {

struct LinearLimitOptions {
  double gamma0_min = 1e-7;   // only gamma0 >= this (to a relative 1e-9) are used
  std::size_t n_points = 3;   // the n smallest such amplitudes; >= 3
  double significance = 2.0;  // slope significant when |s| > significance * SE(s)
};

// kStatic: not extrapolated; G_static of the stiffness matrix (SPEC §7), exact (uncertainty 0).
enum class LinearLimitMethod { kLinearFit, kPlateauMean, kStatic };

struct LinearLimit {
  double g_lin = 0.0;
  double uncertainty = 0.0;  // standard error of g_lin
  double slope = 0.0;        // dG/dgamma0 of the line (0 for a plateau)
  double slope_error = 0.0;
  LinearLimitMethod method = LinearLimitMethod::kLinearFit;
  std::vector<std::size_t> used;  // indices into the input, ascending gamma0
  // (G_lin - G at the smallest used gamma0) / G_lin: how far the data are from the limit.
  double relative_drop = 0.0;
};

// `gamma0` and `g` are one amplitude sweep at fixed (mu, phi), in any order. Throws
// std::invalid_argument naming the offending value: sizes differ, a non-finite or non-positive
// gamma0, a non-finite G, n_points < 3, fewer than n_points amplitudes >= gamma0_min, or all
// selected amplitudes equal.
LinearLimit extrapolate_to_zero_amplitude(std::span<const double> gamma0, std::span<const double> g,
                                          const LinearLimitOptions& options = {});

}  // namespace fj::analysis
