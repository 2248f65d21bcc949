#include "report/Stats.h"

#include <cmath>
#include <limits>

namespace fj::report {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double spread(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  if (v.size() == 1) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double standard_error(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  return spread(v) / std::sqrt(static_cast<double>(v.size()));
}

Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  Line l;
  l.n = x.size();
  l.slope = l.intercept = l.slope_error = kNaN;
  if (x.size() != y.size() || x.size() < 2) return l;
  const double mx = mean(x), my = mean(y);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  if (!(sxx > 0.0)) return l;
  l.slope = sxy / sxx;
  l.intercept = my - l.slope * mx;
  if (x.size() >= 3) {
    double rss = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double r = y[k] - l.intercept - l.slope * x[k];
      rss += r * r;
    }
    l.slope_error = std::sqrt(rss / static_cast<double>(x.size() - 2) / sxx);
  }
  return l;
}

}  // namespace fj::report
