#pragma once
// A thin RAII wrapper around GSL's gsl_multifit_nlinear (trust region, Levenberg-Marquardt),
// shared by the scaling fit and the G0 fit. It minimises chi^2 = sum_i r_i(p)^2 and reports the
// parameters, their covariance and standard errors, and whether it converged. It never throws
// on non-convergence: the result carries `converged = false` and a message saying why.

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fj::analysis {

struct LeastSquaresProblem {
  std::size_t n_residuals = 0;
  std::size_t n_params = 0;
  // r(p): fills `residuals` (length n_residuals). Must be finite; a non-finite value stops the
  // fit with converged = false.
  std::function<void(std::span<const double> params, std::span<double> residuals)> residuals;
  // Optional analytic Jacobian J_ij = d r_i / d p_j, row-major n_residuals x n_params. Empty:
  // GSL's forward finite differences.
  std::function<void(std::span<const double> params, std::span<double> jacobian)> jacobian;
};

struct LeastSquaresOptions {
  std::size_t max_iterations = 500;
  double xtol = 1e-10;  // relative step size test
  double gtol = 1e-12;  // scaled gradient test
  double ftol = 0.0;    // relative change of |r|; 0 disables it
  // true when the residuals are not divided by known data errors: the covariance (J^T J)^-1 is
  // then multiplied by chi^2/dof (the usual estimate of the unknown error variance). false when
  // residuals are (y - model)/sigma_y with known sigma_y: (J^T J)^-1 as it is.
  bool scale_covariance = true;
};

struct LeastSquaresResult {
  std::vector<double> params;
  std::vector<double> std_errors;  // sqrt of the covariance diagonal
  std::vector<double> covariance;  // row-major n_params x n_params
  double chi2 = 0.0;               // sum of squared residuals at `params`
  std::size_t dof = 0;             // n_residuals - n_params
  std::size_t iterations = 0;
  bool converged = false;
  std::string message;  // why the solver stopped, or what went wrong
};

class NonlinearLeastSquares {
 public:
  // Throws std::invalid_argument when the problem is malformed (no residual function, zero
  // parameters, or fewer residuals than parameters plus one: a fit needs dof >= 1).
  explicit NonlinearLeastSquares(LeastSquaresProblem problem, LeastSquaresOptions options = {});
  ~NonlinearLeastSquares();
  NonlinearLeastSquares(const NonlinearLeastSquares&) = delete;
  NonlinearLeastSquares& operator=(const NonlinearLeastSquares&) = delete;

  // Runs LM from `initial` (length n_params, finite). Reuses the workspace on each call.
  [[nodiscard]] LeastSquaresResult solve(std::span<const double> initial);

 private:
  struct Workspace;
  LeastSquaresProblem problem_;
  LeastSquaresOptions options_;
  std::unique_ptr<Workspace> workspace_;
};

// Throws std::runtime_error("<what>: <message>") unless the fit converged.
void require_converged(const LeastSquaresResult& result, std::string_view what);

}  // namespace fj::analysis
