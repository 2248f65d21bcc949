#pragma once
// The fit G_lin(mu, phi) = G0(mu) + A(mu) (phi - phi_c)^a at one mu (SPEC §4, paper Eq. 8),
// over phi - phi_c in {1e-4, 2e-4, 5e-4, 1e-3, 1e-2} in the paper, by Levenberg-Marquardt
// (NonlinearLeastSquares) on the absolute residuals G_lin - model (divided by the errors when
// given). Start: for each a on a grid 0.05, 0.10, ..., 3.00 the model is linear in (G0, A); the
// a with the smallest linear chi^2 and its (G0, A) start LM, so that no starting guess is needed.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analysis/NonlinearLeastSquares.h"

namespace fj::analysis {

struct G0FitOptions {
  LeastSquaresOptions solver;  // scale_covariance is set from whether errors are given
};

struct G0FitResult {
  double g0 = 0.0;
  double amplitude = 0.0;  // A
  double exponent = 0.0;   // a
  double g0_error = 0.0;
  double amplitude_error = 0.0;
  double exponent_error = 0.0;
  std::vector<double> covariance;  // 3 x 3, order (G0, A, a)
  double chi2 = 0.0;
  std::size_t dof = 0;
  std::size_t iterations = 0;
  bool converged = false;
  std::string message;
};

// `dphi` = phi - phi_c (> 0, finite), `g_lin` finite, `errors` empty or one > 0 per point.
// Needs at least 4 points (dof >= 1). Throws std::invalid_argument naming the offending value;
// non-convergence is reported by converged = false.
[[nodiscard]] G0FitResult fit_g0(std::span<const double> dphi, std::span<const double> g_lin,
                                 std::span<const double> errors = {},
                                 const G0FitOptions& options = {});

// fit_g0 with phi_c's error propagated: fitted again with every dphi moved by -/+ its
// phi_c error, half the change of each parameter is its phi_c part (the whole change when only
// one side keeps every dphi > 0, none when neither does). `phi_c_errors` one per point, >= 0.
struct G0FitWithPhiC {
  G0FitResult fit;
  double g0_phi_c = 0.0, exponent_phi_c = 0.0, amplitude_phi_c = 0.0;  // the phi_c parts
};
[[nodiscard]] G0FitWithPhiC fit_g0_with_phi_c(std::span<const double> dphi,
                                              std::span<const double> g_lin,
                                              std::span<const double> errors,
                                              std::span<const double> phi_c_errors,
                                              const G0FitOptions& options = {});

}  // namespace fj::analysis
