#include "analysis/JumpFit.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/Format.h"
#include "analysis/LineFit.h"

namespace fj::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The weighted line y = c0 + c1 t (or y = c1 t when !with_constant) by the project's one line
// fit (LineFit.h); returns chi^2 (infinite when t has no spread) and the unscaled variance of c0.
double linear_fit(const std::vector<double>& t, std::span<const double> y,
                  const std::vector<double>& sigma, bool with_constant, double& c0, double& c1,
                  double& var_c0) {
  try {
    const LineFit f = with_constant ? fit_line(t, y, sigma) : fit_line_through_origin(t, y, sigma);
    c0 = f.intercept;
    c1 = f.slope;
    var_c0 = f.intercept_variance_unscaled;
    return f.chi2;
  } catch (const std::invalid_argument&) {
    return kInf;
  }
}

}  // namespace

JumpFitResult fit_jump(std::span<const double> dphi, std::span<const double> g,
                       std::span<const double> errors, double gap) {
  const std::string what = "fit_jump: ";
  const std::size_t n = dphi.size();
  if (g.size() != n || (!errors.empty() && errors.size() != n))
    throw std::invalid_argument(what + "dphi, G and errors differ in length");
  if (n < 4) throw std::invalid_argument(what + std::to_string(n) + " points; need at least 4");
  if (!(gap > 0.0) || !std::isfinite(gap))
    throw std::invalid_argument(what + "gap " + fmt(gap) + "; need > 0");
  std::vector<double> sigma(n, 1.0);  // unit errors when none are given: chi^2 is the RSS
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(dphi[i]) || dphi[i] < 0.0 || !std::isfinite(g[i]))
      throw std::invalid_argument(what + "point " + std::to_string(i) + ": dphi = " +
                                  fmt(dphi[i]) + ", G = " + fmt(g[i]));
    if (!errors.empty()) {
      if (!(errors[i] > 0.0) || !std::isfinite(errors[i]))
        throw std::invalid_argument(what + "error " + fmt(errors[i]) + " at point " +
                                    std::to_string(i));
      sigma[i] = errors[i];
    }
  }
  JumpFitResult r;
  r.n = n;
  r.dof = n - 3;
  r.chi2_jump = r.chi2_continuous = kInf;
  std::vector<double> t(n);
  double best_var = 0.0;
  for (int k = 1; k <= 60; ++k) {
    const double a = 0.05 * k;
    for (std::size_t i = 0; i < n; ++i) t[i] = std::pow(dphi[i], a);
    double c0 = 0, c1 = 0, var = 0;
    double chi2 = linear_fit(t, g, sigma, true, c0, c1, var);
    if (c0 < 0.0) {  // J >= 0: the least squares on the bound J = 0 (var from the free fit)
      double unused = 0;
      chi2 = linear_fit(t, g, sigma, false, c0, c1, unused);
    }
    if (chi2 < r.chi2_jump) {
      r.chi2_jump = chi2;
      r.jump = c0;
      r.exponent = a;
      best_var = var;
    }
    for (int e = 0; e < 40; ++e) {
      const double eps = gap * (e + 0.5) / 40.0;
      for (std::size_t i = 0; i < n; ++i) t[i] = std::pow(dphi[i] + eps, a);
      double d0 = 0, d1 = 0, dv = 0;
      const double chi2c = linear_fit(t, g, sigma, false, d0, d1, dv);
      if (chi2c < r.chi2_continuous) {
        r.chi2_continuous = chi2c;
        r.beta = a;
        r.eps = eps;
      }
    }
  }
  const double dof = static_cast<double>(r.dof);
  const double reduced_jump = r.chi2_jump / dof, reduced_best = std::min(r.chi2_jump, r.chi2_continuous) / dof;
  // Known errors: scaled up only when the points scatter more; unknown: the residuals' scale.
  r.jump_error = std::sqrt(best_var * (errors.empty() ? reduced_jump : std::max(1.0, reduced_jump)));
  // The difference in units of the better model's reduced chi^2, so that either model can be
  // the one rejected.
  const double scale = errors.empty() ? reduced_best : std::max(1.0, reduced_best);
  const double diff = r.chi2_continuous - r.chi2_jump;
  r.delta = scale > 0.0 ? diff / scale : (diff > 0.0 ? kInf : diff < 0.0 ? -kInf : 0.0);
  return r;
}

}  // namespace fj::analysis
