#include "analysis/NonlinearLeastSquares.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <stdexcept>

namespace fj::analysis {
namespace {

struct VectorDeleter {
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
struct NlinearDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
using VectorPtr = std::unique_ptr<gsl_vector, VectorDeleter>;
using MatrixPtr = std::unique_ptr<gsl_matrix, MatrixDeleter>;

// What the C callbacks see. GSL's driver overwrites a callback's error status with its own
// convergence test, so a failure is recorded here and checked after the driver returns.
struct CallbackContext {
  const LeastSquaresProblem* problem = nullptr;
  std::vector<double> params;
  std::vector<double> residuals;
  std::vector<double> jacobian;
  bool failed = false;
  std::string failure;
};

void copy_in(const gsl_vector* x, std::vector<double>& out) {
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = gsl_vector_get(x, j);
}

int residual_trampoline(const gsl_vector* x, void* data, gsl_vector* f) {
  auto& ctx = *static_cast<CallbackContext*>(data);
  copy_in(x, ctx.params);
  ctx.problem->residuals(ctx.params, ctx.residuals);
  for (std::size_t i = 0; i < ctx.residuals.size(); ++i) {
    const double r = ctx.residuals[i];
    if (!std::isfinite(r) && !ctx.failed) {
      ctx.failed = true;
      ctx.failure = "residual " + std::to_string(i) + " is not finite (" + std::to_string(r) + ")";
    }
    gsl_vector_set(f, i, r);
  }
  return ctx.failed ? GSL_EDOM : GSL_SUCCESS;
}

int jacobian_trampoline(const gsl_vector* x, void* data, gsl_matrix* J) {
  auto& ctx = *static_cast<CallbackContext*>(data);
  copy_in(x, ctx.params);
  ctx.problem->jacobian(ctx.params, ctx.jacobian);
  const std::size_t p = ctx.params.size();
  for (std::size_t i = 0; i < J->size1; ++i) {
    for (std::size_t j = 0; j < p; ++j) {
      const double v = ctx.jacobian[i * p + j];
      if (!std::isfinite(v) && !ctx.failed) {
        ctx.failed = true;
        ctx.failure =
            "Jacobian entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite";
      }
      gsl_matrix_set(J, i, j, v);
    }
  }
  return ctx.failed ? GSL_EDOM : GSL_SUCCESS;
}

// Relative tolerance on the diagonal of R (pivoted QR of J) below which GSL's covariance treats
// a column as dependent: a few hundred ulps, far below any conditioning our fits reach.
constexpr double kRankTolerance = 1e-13;

std::string stop_reason(int info) {
  switch (info) {
    case 1:
      return "converged: small step (xtol)";
    case 2:
      return "converged: small gradient (gtol)";
    case 3:
      return "converged: small change of |r| (ftol)";
    default:
      return "converged";
  }
}

}  // namespace

struct NonlinearLeastSquares::Workspace {
  std::unique_ptr<gsl_multifit_nlinear_workspace, NlinearDeleter> solver;
  MatrixPtr covariance;
  VectorPtr start;
};

NonlinearLeastSquares::NonlinearLeastSquares(LeastSquaresProblem problem,
                                             LeastSquaresOptions options)
    : problem_(std::move(problem)), options_(options), workspace_(std::make_unique<Workspace>()) {
  if (!problem_.residuals)
    throw std::invalid_argument("NonlinearLeastSquares: no residual function");
  if (problem_.n_params == 0) throw std::invalid_argument("NonlinearLeastSquares: 0 parameters");
  // GSL aborts the program (its default error handler) when n < p; we refuse first, and also
  // n == p, for which no standard error can be estimated.
  if (problem_.n_residuals <= problem_.n_params) {
    throw std::invalid_argument("NonlinearLeastSquares: " + std::to_string(problem_.n_residuals) +
                                " residuals for " + std::to_string(problem_.n_params) +
                                " parameters; need at least one more residual than parameters");
  }
  if (options_.max_iterations == 0) {
    throw std::invalid_argument("NonlinearLeastSquares: max_iterations must be >= 1");
  }
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = gsl_multifit_nlinear_trs_lm;
  workspace_->solver.reset(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params,
                                                      problem_.n_residuals, problem_.n_params));
  workspace_->covariance.reset(gsl_matrix_alloc(problem_.n_params, problem_.n_params));
  workspace_->start.reset(gsl_vector_alloc(problem_.n_params));
  if (!workspace_->solver || !workspace_->covariance || !workspace_->start) {
    throw std::runtime_error("NonlinearLeastSquares: GSL allocation failed");
  }
}

NonlinearLeastSquares::~NonlinearLeastSquares() = default;

LeastSquaresResult NonlinearLeastSquares::solve(std::span<const double> initial) {
  const std::size_t n = problem_.n_residuals;
  const std::size_t p = problem_.n_params;
  if (initial.size() != p) {
    throw std::invalid_argument("NonlinearLeastSquares::solve: " + std::to_string(initial.size()) +
                                " initial values for " + std::to_string(p) + " parameters");
  }
  for (std::size_t j = 0; j < p; ++j) {
    if (!std::isfinite(initial[j])) {
      throw std::invalid_argument("NonlinearLeastSquares::solve: initial value " +
                                  std::to_string(j) + " is not finite");
    }
    gsl_vector_set(workspace_->start.get(), j, initial[j]);
  }

  CallbackContext ctx;
  ctx.problem = &problem_;
  ctx.params.resize(p);
  ctx.residuals.resize(n);
  if (problem_.jacobian) ctx.jacobian.resize(n * p);

  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residual_trampoline;
  fdf.df = problem_.jacobian ? jacobian_trampoline : nullptr;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &ctx;

  LeastSquaresResult result;
  result.dof = n - p;
  gsl_multifit_nlinear_workspace* w = workspace_->solver.get();
  const int init_status = gsl_multifit_nlinear_init(workspace_->start.get(), &fdf, w);
  int info = 0;
  int status = init_status;
  if (init_status == GSL_SUCCESS && !ctx.failed) {
    status = gsl_multifit_nlinear_driver(options_.max_iterations, options_.xtol, options_.gtol,
                                         options_.ftol, nullptr, nullptr, &info, w);
  }
  result.iterations = gsl_multifit_nlinear_niter(w);

  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  result.params.resize(p);
  for (std::size_t j = 0; j < p; ++j) result.params[j] = gsl_vector_get(x, j);
  gsl_blas_ddot(f, f, &result.chi2);

  if (ctx.failed) {
    result.message = "fit failed: " + ctx.failure;
    return result;
  }
  if (status != GSL_SUCCESS) {
    result.message = status == GSL_EMAXITER
                         ? "did not converge in " + std::to_string(options_.max_iterations) +
                               " iterations (or no step reduced chi^2)"
                         : std::string("did not converge: ") + gsl_strerror(status);
    return result;
  }

  // Covariance (J^T J)^-1 at the solution (J of the weighted residuals), scaled by
  // chi^2/dof when the data errors are unknown.
  const gsl_matrix* J = gsl_multifit_nlinear_jac(w);
  // GSL zeroes the rows and columns of columns of J it finds linearly dependent (|R_kk| <=
  // epsrel |R_11| in its pivoted QR), so a zero or non-finite diagonal means that parameter is
  // not determined by the data.
  gsl_multifit_nlinear_covar(J, kRankTolerance, workspace_->covariance.get());
  const double scale =
      options_.scale_covariance ? result.chi2 / static_cast<double>(result.dof) : 1.0;
  result.covariance.resize(p * p);
  result.std_errors.resize(p);
  for (std::size_t i = 0; i < p; ++i) {
    const double unscaled = gsl_matrix_get(workspace_->covariance.get(), i, i);
    if (!(unscaled > 0.0) || !std::isfinite(unscaled)) {
      result.message = "converged, but parameter " + std::to_string(i) +
                       " is not determined by the data (singular Jacobian)";
      return result;
    }
    for (std::size_t j = 0; j < p; ++j) {
      result.covariance[i * p + j] = scale * gsl_matrix_get(workspace_->covariance.get(), i, j);
    }
    result.std_errors[i] = std::sqrt(result.covariance[i * p + i]);
  }
  result.converged = true;
  result.message =
      stop_reason(info) + " after " + std::to_string(result.iterations) + " iterations";
  return result;
}

void require_converged(const LeastSquaresResult& result, std::string_view what) {
  if (!result.converged) throw std::runtime_error(std::string(what) + ": " + result.message);
}

}  // namespace fj::analysis
