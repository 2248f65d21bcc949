#pragma once
// The scaling fit of SPEC §4 (paper Eq. 3 and supplement Eq. S16):
//   G / G_lin = F(x),  x = gamma0 / (mu^b1 (phi - phi_c)^b2),  F(x) = 1 / (1 + exp(A0 + A1 ln x)),
// fitted for (b1, b2, A0, A1) by Levenberg-Marquardt (NonlinearLeastSquares); c = A1.
//
// Residuals (docs/analysis.md): by default r = ln(G/G_lin) - ln F(x), i.e. relative deviations,
// because the data span F ~ 1 down to F ~ 1e-2 and their scatter is multiplicative; the absolute
// residual G/G_lin - F(x) is available. Without data errors the covariance is scaled by
// chi^2/dof; with errors (all points or none) residuals are divided by them and it is not.
//
// Second plateau (paper: "the scaling law cannot be applied to the region of the second
// plateau"): at small mu and large gamma0, G stops falling with F and flattens at the
// frictionless G(mu = 0). Rule: a point with a frictionless reference G_fl > 0 (same phi, gamma0)
// is excluded when
//   (a) |G - G_fl| <= plateau_rtol G_fl      (it sits on the frictionless value), and
//   (b) G_fl <= max_frictionless_ratio G_lin  (the two plateaus are distinct, so sitting on G_fl
//                                             means the point has crossed over);
// plus any point for which the optional user predicate returns true. Every excluded point is
// listed with its reason.

#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "analysis/NonlinearLeastSquares.h"

namespace fj::analysis {

struct ScalingPoint {
  double mu = 0.0;      // > 0
  double dphi = 0.0;    // phi - phi_c > 0
  double gamma0 = 0.0;  // > 0
  double g = 0.0;       // G(gamma0, mu, phi)
  double g_lin = 0.0;   // G_lin(mu, phi) > 0
  // G(gamma0, mu = 0, phi); NaN when not known (the plateau rule then does not apply).
  double g_frictionless = std::numeric_limits<double>::quiet_NaN();
  // Error of the residual: of G/G_lin (absolute residual) or of ln(G/G_lin), i.e. the relative
  // error (log residual). 0 = not given; give it for all points or for none.
  double error = 0.0;
};

struct ScalingParams {
  double b1 = 1.0;
  double b2 = 1.0;
  double a0 = 0.0;
  double a1 = 1.0;  // = c
};

enum class ScalingResidual { kLog, kAbsolute };

struct SecondPlateauRule {
  double plateau_rtol = 0.05;
  double max_frictionless_ratio = 0.9;
  std::function<bool(const ScalingPoint&)> exclude;  // optional extra rule
};

struct ScalingFitOptions {
  ScalingParams initial;
  ScalingResidual residual = ScalingResidual::kLog;
  SecondPlateauRule second_plateau;
  LeastSquaresOptions solver;  // scale_covariance is set from whether errors are given
};

struct ExcludedPoint {
  std::size_t index = 0;
  std::string reason;
};

struct ScalingFitResult {
  ScalingParams params;
  ScalingParams std_errors;
  std::vector<double> covariance;  // 4 x 4, order (b1, b2, A0, A1)
  double chi2 = 0.0;
  std::size_t dof = 0;
  double reduced_chi2 = 0.0;
  std::size_t iterations = 0;
  bool converged = false;
  std::string message;
  std::vector<std::size_t> used;        // indices into the input
  std::vector<ExcludedPoint> excluded;  // indices into the input, with the reason
};

// F(x) for x > 0, evaluated without overflow.
double scaling_function(double x, double a0, double a1);
// x = gamma0 / (mu^b1 dphi^b2).
double scaling_variable(const ScalingPoint& p, const ScalingParams& params);
// The reason a point is in the second plateau by `rule`, or "" when it is not.
std::string second_plateau_reason(const ScalingPoint& p, const SecondPlateauRule& rule);

// Throws std::invalid_argument naming the offending point (index and mu, dphi, gamma0) when a
// value is out of range (mu, dphi, gamma0, G_lin must be > 0 and finite; G finite, and > 0 for
// the log residual; errors given for some points but not all, or not > 0), or when fewer than 5
// points remain after the exclusions. Non-convergence is not thrown: converged = false.
[[nodiscard]] ScalingFitResult fit_scaling(std::span<const ScalingPoint> points,
                                           const ScalingFitOptions& options = {});

// The fit with phi_c's error: the fit again with every dphi moved by -/+ its point's phi_c
// error (phi_c_errors, one per point); half the change of each parameter (all of it when one
// side leaves dphi > 0 or does not converge) joins its standard error in quadrature, and is
// also given alone. As fit_g0_with_phi_c (G0Fit.h) for the other fit.
struct ScalingFitWithPhiC {
  ScalingFitResult fit;
  ScalingParams phi_c_errors;  // zero when the fit did not converge or neither side could move
};
[[nodiscard]] ScalingFitWithPhiC fit_scaling_with_phi_c(std::span<const ScalingPoint> points,
                                                        std::span<const double> phi_c_errors,
                                                        const ScalingFitOptions& options = {});

}  // namespace fj::analysis
