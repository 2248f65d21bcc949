#pragma once
// The one straight-line least squares of the project, y = intercept + slope x (or y = slope x
// through the origin), by GSL (gsl_fit_wlinear / gsl_fit_linear, gsl_fit_wmul / gsl_fit_mul).
//
// With per-point errors sigma_i (all > 0) the fit is weighted, w_i = 1 / sigma_i^2, and the
// parameter errors are the weighted fit's, scaled up by sqrt(chi2 / dof) when the points scatter
// more than their errors (chi2 / dof > 1): "errors that are at least what the scatter says".
// Without errors the fit is unweighted and the errors come from the residuals (GSL's
// gsl_fit_linear: s^2 = RSS / dof). dof = n - 2 (n - 1 through the origin); the errors need
// dof >= 1 and are NaN otherwise.

#include <cstddef>
#include <span>

namespace fj::analysis {

struct LineFit {
  double intercept = 0.0, slope = 0.0;
  double intercept_error = 0.0, slope_error = 0.0;
  double covariance = 0.0;  // cov(intercept, slope)
  // A weighted fit's variance of the intercept before any scaling by chi2 / dof, (X^T W X)^-1_00
  // (0 through the origin; NaN unweighted, whose variances only the residuals give).
  double intercept_variance_unscaled = 0.0;
  double chi2 = 0.0;        // weighted sum of squared residuals (the RSS when unweighted)
  std::size_t n = 0, dof = 0;
  bool weighted = false;
  // R^2 = 1 - RSS / sum y^2 (uncentred) and 1 - RSS / sum (y - <y>)^2, RSS unweighted.
  double r_squared = 0.0, r_squared_centered = 0.0;
};

// Throws std::invalid_argument naming the offending value: sizes differ, fewer than 2 points
// (for the slope and its error), a non-finite value, a non-positive error, or no spread in x (all x = 0
// through the origin).
LineFit fit_line(std::span<const double> x, std::span<const double> y,
                 std::span<const double> errors = {});
LineFit fit_line_through_origin(std::span<const double> x, std::span<const double> y,
                                std::span<const double> errors = {});

// The factor k of a "2 sigma" interval with `dof` degrees of freedom: the two-sided 95.45%
// quantile of Student's t (2 for infinite dof; 13.97 for dof = 1, 2.52 for dof = 5).
double coverage_factor(double dof);

}  // namespace fj::analysis
