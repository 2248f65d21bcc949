#include "analysis/G0Fit.h"
#include "analysis/Format.h"
#include "analysis/LineFit.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fj::analysis {

G0FitResult fit_g0(std::span<const double> dphi, std::span<const double> g_lin,
                   std::span<const double> errors, const G0FitOptions& options) {
  const std::string what = "fit_g0: ";
  const std::size_t n = dphi.size();
  if (g_lin.size() != n) {
    throw std::invalid_argument(what + std::to_string(n) + " values of phi - phi_c but " +
                                std::to_string(g_lin.size()) + " of G_lin");
  }
  if (!errors.empty() && errors.size() != n) {
    throw std::invalid_argument(what + std::to_string(errors.size()) + " errors for " +
                                std::to_string(n) + " points");
  }
  if (n < 4) {
    throw std::invalid_argument(what + std::to_string(n) +
                                " points for 3 parameters; need at least 4");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(dphi[i]) || !(dphi[i] > 0.0)) {
      throw std::invalid_argument(what + "phi - phi_c = " + fmt(dphi[i]) + " at point " +
                                  std::to_string(i) + "; need > 0");
    }
    if (!std::isfinite(g_lin[i])) {
      throw std::invalid_argument(what + "G_lin = " + fmt(g_lin[i]) + " at point " +
                                  std::to_string(i) + " is not finite");
    }
    if (!errors.empty() && (!std::isfinite(errors[i]) || !(errors[i] > 0.0))) {
      throw std::invalid_argument(what + "error = " + fmt(errors[i]) + " at point " +
                                  std::to_string(i) + "; need > 0");
    }
  }
  std::vector<double> inv_err(n, 1.0), ln_dphi(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors.empty()) inv_err[i] = 1.0 / errors[i];
    ln_dphi[i] = std::log(dphi[i]);
  }

  // Start from the best a of a grid (the model is linear in G0 and A at fixed a).
  double best_chi2 = std::numeric_limits<double>::infinity();
  double start[3] = {0.0, 0.0, 0.5};
  std::vector<double> t(n);
  for (int k = 1; k <= 60; ++k) {
    const double a = 0.05 * k;
    for (std::size_t i = 0; i < n; ++i) t[i] = std::exp(a * ln_dphi[i]);
    // At fixed a the model G0 + A t is a straight line in t: the project's one line fit.
    LineFit line;
    try {
      line = fit_line(t, g_lin, errors);
    } catch (const std::invalid_argument&) {
      continue;  // every t equal: no line at this a
    }
    if (line.chi2 < best_chi2) {
      best_chi2 = line.chi2;
      start[0] = line.intercept;
      start[1] = line.slope;
      start[2] = a;
    }
  }
  if (!std::isfinite(best_chi2)) {
    throw std::invalid_argument(what + "all phi - phi_c are equal; the fit needs distinct values");
  }

  LeastSquaresProblem problem;
  problem.n_residuals = n;
  problem.n_params = 3;
  problem.residuals = [&](std::span<const double> q, std::span<double> r) {
    for (std::size_t i = 0; i < n; ++i) {
      r[i] = inv_err[i] * (g_lin[i] - q[0] - q[1] * std::exp(q[2] * ln_dphi[i]));
    }
  };
  problem.jacobian = [&](std::span<const double> q, std::span<double> J) {
    for (std::size_t i = 0; i < n; ++i) {
      const double p = std::exp(q[2] * ln_dphi[i]);
      J[3 * i + 0] = -inv_err[i];
      J[3 * i + 1] = -inv_err[i] * p;
      J[3 * i + 2] = -inv_err[i] * q[1] * p * ln_dphi[i];
    }
  };
  LeastSquaresOptions solver = options.solver;
  solver.scale_covariance = errors.empty();
  NonlinearLeastSquares nls(std::move(problem), solver);
  const LeastSquaresResult fit = nls.solve(start);

  G0FitResult out;
  out.g0 = fit.params[0];
  out.amplitude = fit.params[1];
  out.exponent = fit.params[2];
  if (fit.std_errors.size() == 3) {
    out.g0_error = fit.std_errors[0];
    out.amplitude_error = fit.std_errors[1];
    out.exponent_error = fit.std_errors[2];
  } else {
    out.g0_error = out.amplitude_error = out.exponent_error =
        std::numeric_limits<double>::quiet_NaN();
  }
  out.covariance = fit.covariance;
  out.chi2 = fit.chi2;
  out.dof = fit.dof;
  out.iterations = fit.iterations;
  out.converged = fit.converged;
  out.message = "G0 fit: " + fit.message;
  return out;
}

G0FitWithPhiC fit_g0_with_phi_c(std::span<const double> dphi, std::span<const double> g_lin,
                                std::span<const double> errors,
                                std::span<const double> phi_c_errors,
                                const G0FitOptions& options) {
  if (phi_c_errors.size() != dphi.size())
    throw std::invalid_argument("fit_g0_with_phi_c: one phi_c error per point");
  G0FitWithPhiC out;
  out.fit = fit_g0(dphi, g_lin, errors, options);
  if (!out.fit.converged) return out;
  std::vector<G0FitResult> moved;
  for (double sign : {-1.0, 1.0}) {
    std::vector<double> d(dphi.begin(), dphi.end());
    bool positive = true;
    for (std::size_t k = 0; k < d.size(); ++k) {
      d[k] += sign * phi_c_errors[k];
      positive = positive && d[k] > 0.0;
    }
    if (!positive) continue;
    const G0FitResult f = fit_g0(d, g_lin, errors, options);
    if (f.converged) moved.push_back(f);
  }
  const auto part = [&](double G0FitResult::*member) {
    if (moved.empty()) return 0.0;
    return moved.size() == 2 ? 0.5 * std::fabs(moved.back().*member - moved.front().*member)
                             : std::fabs(moved.front().*member - out.fit.*member);
  };
  out.g0_phi_c = part(&G0FitResult::g0);
  out.exponent_phi_c = part(&G0FitResult::exponent);
  out.amplitude_phi_c = part(&G0FitResult::amplitude);
  return out;
}

}  // namespace fj::analysis
