#include "analysis/ScalingFit.h"
#include "analysis/Format.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fj::analysis {
namespace {

std::string describe(std::size_t i, const ScalingPoint& p) {
  return "point " + std::to_string(i) + " (mu = " + fmt(p.mu) + ", phi - phi_c = " + fmt(p.dphi) +
         ", gamma0 = " + fmt(p.gamma0) + ")";
}

// ln(1 + e^u) and e^u / (1 + e^u), stable for any u.
double softplus(double u) {
  return u > 0.0 ? u + std::log1p(std::exp(-u)) : std::log1p(std::exp(u));
}
double logistic(double u) {
  return u > 0.0 ? 1.0 / (1.0 + std::exp(-u)) : std::exp(u) / (1.0 + std::exp(u));
}

void validate(std::span<const ScalingPoint> points, ScalingResidual residual) {
  std::size_t with_error = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ScalingPoint& p = points[i];
    auto positive = [&](double v, const char* name) {
      if (!std::isfinite(v) || !(v > 0.0)) {
        throw std::invalid_argument("fit_scaling: " + describe(i, p) + ": " + name + " = " +
                                    fmt(v) + "; need a finite value > 0");
      }
    };
    positive(p.mu, "mu");
    positive(p.dphi, "phi - phi_c");
    positive(p.gamma0, "gamma0");
    positive(p.g_lin, "G_lin");
    if (!std::isfinite(p.g)) {
      throw std::invalid_argument("fit_scaling: " + describe(i, p) + ": G = " + fmt(p.g) +
                                  " is not finite");
    }
    if (residual == ScalingResidual::kLog && !(p.g > 0.0)) {
      throw std::invalid_argument("fit_scaling: " + describe(i, p) + ": G = " + fmt(p.g) +
                                  " <= 0, so ln(G/G_lin) is undefined; drop the point or use "
                                  "the absolute residual");
    }
    if (p.error != 0.0) {
      positive(p.error, "error");
      ++with_error;
    }
  }
  if (with_error != 0 && with_error != points.size()) {
    throw std::invalid_argument("fit_scaling: errors given for " + std::to_string(with_error) +
                                " of " + std::to_string(points.size()) +
                                " points; give them for all or none");
  }
}

}  // namespace

double scaling_function(double x, double a0, double a1) {
  return 1.0 / (1.0 + std::exp(std::min(a0 + a1 * std::log(x), 700.0)));
}

double scaling_variable(const ScalingPoint& p, const ScalingParams& q) {
  return std::exp(std::log(p.gamma0) - q.b1 * std::log(p.mu) - q.b2 * std::log(p.dphi));
}

std::string second_plateau_reason(const ScalingPoint& p, const SecondPlateauRule& rule) {
  if (std::isfinite(p.g_frictionless) && p.g_frictionless > 0.0) {
    const double g_fl = p.g_frictionless;
    if (std::abs(p.g - g_fl) <= rule.plateau_rtol * g_fl &&
        g_fl <= rule.max_frictionless_ratio * p.g_lin) {
      return "second plateau: G = " + fmt(p.g) + " within " + fmt(rule.plateau_rtol) +
             " of G(mu=0) = " + fmt(g_fl) + " (G_lin = " + fmt(p.g_lin) + ")";
    }
  }
  if (rule.exclude && rule.exclude(p)) return "excluded by the user rule";
  return "";
}

ScalingFitResult fit_scaling(std::span<const ScalingPoint> points,
                             const ScalingFitOptions& options) {
  validate(points, options.residual);
  ScalingFitResult result;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::string reason = second_plateau_reason(points[i], options.second_plateau);
    if (reason.empty()) {
      result.used.push_back(i);
    } else {
      result.excluded.push_back({i, std::move(reason)});
    }
  }
  if (result.used.size() < 5) {
    throw std::invalid_argument(
        "fit_scaling: " + std::to_string(result.used.size()) + " points left after excluding " +
        std::to_string(result.excluded.size()) + "; need at least 5 for 4 parameters");
  }

  // Per used point: ln gamma0, ln mu, ln dphi, y = G/G_lin and the divisor of its residual.
  struct Row {
    double ln_gamma0, ln_mu, ln_dphi, y, ln_y, inv_error;
  };
  std::vector<Row> rows;
  rows.reserve(result.used.size());
  const bool have_errors = points.front().error > 0.0;
  for (std::size_t i : result.used) {
    const ScalingPoint& p = points[i];
    const double y = p.g / p.g_lin;
    rows.push_back({std::log(p.gamma0), std::log(p.mu), std::log(p.dphi), y,
                    options.residual == ScalingResidual::kLog ? std::log(y) : 0.0,
                    have_errors ? 1.0 / p.error : 1.0});
  }
  const bool log_residual = options.residual == ScalingResidual::kLog;

  // u = A0 + A1 ln x, ln x = ln gamma0 - b1 ln mu - b2 ln dphi; F = 1/(1 + e^u).
  // Log residual r = ln y + ln(1 + e^u), dr/du = 1 - F. Absolute r = y - F, dr/du = F (1 - F).
  LeastSquaresProblem problem;
  problem.n_residuals = rows.size();
  problem.n_params = 4;
  problem.residuals = [&rows, log_residual](std::span<const double> q, std::span<double> r) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& w = rows[i];
      const double u = q[2] + q[3] * (w.ln_gamma0 - q[0] * w.ln_mu - q[1] * w.ln_dphi);
      r[i] = w.inv_error * (log_residual ? w.ln_y + softplus(u) : w.y - (1.0 - logistic(u)));
    }
  };
  problem.jacobian = [&rows, log_residual](std::span<const double> q, std::span<double> J) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& w = rows[i];
      const double ln_x = w.ln_gamma0 - q[0] * w.ln_mu - q[1] * w.ln_dphi;
      const double u = q[2] + q[3] * ln_x;
      const double s = logistic(u);  // 1 - F
      const double dr_du = w.inv_error * (log_residual ? s : s * (1.0 - s));
      J[4 * i + 0] = dr_du * (-q[3] * w.ln_mu);
      J[4 * i + 1] = dr_du * (-q[3] * w.ln_dphi);
      J[4 * i + 2] = dr_du;
      J[4 * i + 3] = dr_du * ln_x;
    }
  };
  LeastSquaresOptions solver = options.solver;
  solver.scale_covariance = !have_errors;
  NonlinearLeastSquares nls(std::move(problem), solver);
  const double start[4] = {options.initial.b1, options.initial.b2, options.initial.a0,
                           options.initial.a1};
  const LeastSquaresResult fit = nls.solve(start);

  result.params = {fit.params[0], fit.params[1], fit.params[2], fit.params[3]};
  if (fit.std_errors.size() == 4) {
    result.std_errors = {fit.std_errors[0], fit.std_errors[1], fit.std_errors[2],
                         fit.std_errors[3]};
  } else {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    result.std_errors = {nan, nan, nan, nan};
  }
  result.covariance = fit.covariance;
  result.chi2 = fit.chi2;
  result.dof = fit.dof;
  result.reduced_chi2 = fit.chi2 / static_cast<double>(fit.dof);
  result.iterations = fit.iterations;
  result.converged = fit.converged;
  result.message = "scaling fit: " + fit.message;
  return result;
}

ScalingFitWithPhiC fit_scaling_with_phi_c(std::span<const ScalingPoint> points,
                                          std::span<const double> phi_c_errors,
                                          const ScalingFitOptions& options) {
  if (phi_c_errors.size() != points.size())
    throw std::invalid_argument("fit_scaling_with_phi_c: " + std::to_string(phi_c_errors.size()) +
                                " phi_c errors for " + std::to_string(points.size()) + " points");
  ScalingFitWithPhiC out{fit_scaling(points, options), {}};
  ScalingFitResult& fit = out.fit;
  std::vector<ScalingFitResult> moved;
  for (double sign : {-1.0, 1.0}) {
    std::vector<ScalingPoint> shifted(points.begin(), points.end());
    bool positive = true;
    for (std::size_t k = 0; k < shifted.size(); ++k) {
      shifted[k].dphi += sign * phi_c_errors[k];
      positive = positive && shifted[k].dphi > 0.0;
    }
    if (!positive) continue;
    ScalingFitResult f = fit_scaling(shifted, options);
    if (f.converged) moved.push_back(std::move(f));
  }
  const auto part = [&](double ScalingParams::*member) {
    if (!fit.converged || moved.empty()) return 0.0;
    const double lo = moved.front().params.*member, hi = moved.back().params.*member;
    return moved.size() == 2 ? 0.5 * std::fabs(hi - lo) : std::fabs(lo - fit.params.*member);
  };
  out.phi_c_errors = {part(&ScalingParams::b1), part(&ScalingParams::b2), part(&ScalingParams::a0),
                      part(&ScalingParams::a1)};
  fit.std_errors.b1 = std::hypot(fit.std_errors.b1, out.phi_c_errors.b1);
  fit.std_errors.b2 = std::hypot(fit.std_errors.b2, out.phi_c_errors.b2);
  fit.std_errors.a0 = std::hypot(fit.std_errors.a0, out.phi_c_errors.a0);
  fit.std_errors.a1 = std::hypot(fit.std_errors.a1, out.phi_c_errors.a1);
  return out;
}

}  // namespace fj::analysis
