#include "analysis/LineThroughOrigin.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fj::analysis {

OriginLineFit fit_line_through_origin(std::span<const double> x, std::span<const double> y) {
  const std::string what = "fit_line_through_origin: ";
  if (x.size() != y.size()) {
    throw std::invalid_argument(what + std::to_string(x.size()) + " x but " +
                                std::to_string(y.size()) + " y");
  }
  if (x.size() < 2) {
    throw std::invalid_argument(what + std::to_string(x.size()) +
                                " points; need at least 2 for a slope and its error");
  }
  double sxx = 0.0, sxy = 0.0, syy = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw std::invalid_argument(what + "point " + std::to_string(i) + " is not finite (x = " +
                                  std::to_string(x[i]) + ", y = " + std::to_string(y[i]) + ")");
    }
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
    syy += y[i] * y[i];
    sy += y[i];
  }
  if (!(sxx > 0.0)) throw std::invalid_argument(what + "all x are 0; the slope is undefined");
  if (!(syy > 0.0)) throw std::invalid_argument(what + "all y are 0; R^2 is undefined");
  OriginLineFit out;
  out.n = x.size();
  out.slope = sxy / sxx;
  const double n = static_cast<double>(x.size());
  const double mean_y = sy / n;
  double ss_centred = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - out.slope * x[i];
    out.rss += e * e;
    ss_centred += (y[i] - mean_y) * (y[i] - mean_y);
  }
  out.slope_error = std::sqrt(out.rss / (n - 1.0) / sxx);
  out.r_squared = 1.0 - out.rss / syy;
  out.r_squared_centered =
      ss_centred > 0.0 ? 1.0 - out.rss / ss_centred : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace fj::analysis
