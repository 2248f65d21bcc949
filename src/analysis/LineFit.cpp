#include "analysis/LineFit.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/Format.h"

namespace fj::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The checks both fits share; returns the weights (empty without errors).
std::vector<double> check(const char* what, std::span<const double> x, std::span<const double> y,
                          std::span<const double> errors, std::size_t min_points) {
  const std::string w = std::string(what) + ": ";
  if (x.size() != y.size())
    throw std::invalid_argument(w + std::to_string(x.size()) + " x but " +
                                std::to_string(y.size()) + " y");
  if (!errors.empty() && errors.size() != x.size())
    throw std::invalid_argument(w + std::to_string(errors.size()) + " errors for " +
                                std::to_string(x.size()) + " points");
  if (x.size() < min_points)
    throw std::invalid_argument(w + std::to_string(x.size()) + " points; need at least " +
                                std::to_string(min_points));
  std::vector<double> weights;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument(w + "point " + std::to_string(i) + " is not finite (x = " +
                                  fmt(x[i]) + ", y = " + fmt(y[i]) + ")");
    if (!errors.empty()) {
      if (!std::isfinite(errors[i]) || !(errors[i] > 0.0))
        throw std::invalid_argument(w + "error " + fmt(errors[i]) + " at point " +
                                    std::to_string(i) + "; need > 0");
      weights.push_back(1.0 / (errors[i] * errors[i]));
    }
  }
  return weights;
}

// Scales a weighted fit's variances by chi2 / dof when that exceeds 1.
double scale_of(const LineFit& f) {
  if (!f.weighted || f.dof == 0) return 1.0;
  return std::max(1.0, f.chi2 / static_cast<double>(f.dof));
}

}  // namespace

LineFit fit_line(std::span<const double> x, std::span<const double> y,
                 std::span<const double> errors) {
  const std::vector<double> w = check("fit_line", x, y, errors, 2);
  LineFit f;
  f.n = x.size();
  f.dof = f.n - 2;
  f.weighted = !w.empty();
  double c00 = 0, c01 = 0, c11 = 0;
  double mx = 0.0;
  for (double v : x) mx += v;
  mx /= static_cast<double>(x.size());
  bool spread = false;
  for (double v : x) spread = spread || v != mx;
  if (!spread) throw std::invalid_argument("fit_line: all x equal " + fmt(mx) + "; no slope");
  if (f.weighted)
    gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &c00,
                    &c01, &c11, &f.chi2);
  else
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &c00, &c01, &c11,
                   &f.chi2);
  f.intercept_variance_unscaled = f.weighted ? c00 : kNaN;
  double rss = 0.0, syy = 0.0, ss_centred = 0.0, my = 0.0;
  for (double v : y) my += v / static_cast<double>(y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    rss += r * r;
    syy += y[i] * y[i];
    ss_centred += (y[i] - my) * (y[i] - my);
  }
  f.r_squared = syy > 0.0 ? 1.0 - rss / syy : kNaN;
  f.r_squared_centered = ss_centred > 0.0 ? 1.0 - rss / ss_centred : kNaN;
  if (f.dof == 0) {
    f.intercept_error = f.slope_error = f.covariance = kNaN;
    return f;
  }
  const double s = scale_of(f);
  f.intercept_error = std::sqrt(c00 * s);
  f.slope_error = std::sqrt(c11 * s);
  f.covariance = c01 * s;
  return f;
}

LineFit fit_line_through_origin(std::span<const double> x, std::span<const double> y,
                                std::span<const double> errors) {
  const std::vector<double> w = check("fit_line_through_origin", x, y, errors, 2);
  LineFit f;
  f.n = x.size();
  f.dof = f.n - 1;
  f.weighted = !w.empty();
  double sxx = 0.0, syy = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += x[i] * x[i];
    syy += y[i] * y[i];
    sy += y[i];
  }
  if (!(sxx > 0.0))
    throw std::invalid_argument("fit_line_through_origin: all x are 0; the slope is undefined");
  double c11 = 0.0;
  if (f.weighted)
    gsl_fit_wmul(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &f.slope, &c11, &f.chi2);
  else
    gsl_fit_mul(x.data(), 1, y.data(), 1, x.size(), &f.slope, &c11, &f.chi2);
  f.slope_error = f.dof > 0 ? std::sqrt(c11 * scale_of(f)) : kNaN;
  f.intercept_error = f.covariance = 0.0;
  double rss = 0.0, ss_centred = 0.0;
  const double mean_y = sy / static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    rss += (y[i] - f.slope * x[i]) * (y[i] - f.slope * x[i]);
    ss_centred += (y[i] - mean_y) * (y[i] - mean_y);
  }
  f.r_squared = syy > 0.0 ? 1.0 - rss / syy : kNaN;
  f.r_squared_centered = ss_centred > 0.0 ? 1.0 - rss / ss_centred : kNaN;
  return f;
}

double coverage_factor(double dof) {
  if (!(dof > 0.0)) return kNaN;
  constexpr double kUpper = 0.5 + 0.5 * 0.954499736103642;  // P(|z| < 2) for a Gaussian
  if (std::isinf(dof)) return 2.0;
  return gsl_cdf_tdist_Pinv(kUpper, dof);
}

}  // namespace fj::analysis
