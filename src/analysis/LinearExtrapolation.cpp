#include "analysis/LinearExtrapolation.h"
#include "analysis/Format.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fj::analysis {
LinearLimit extrapolate_to_zero_amplitude(std::span<const double> gamma0, std::span<const double> g,
                                          const LinearLimitOptions& options) {
  const std::string what = "extrapolate_to_zero_amplitude: ";
  if (gamma0.size() != g.size()) {
    throw std::invalid_argument(what + std::to_string(gamma0.size()) + " amplitudes but " +
                                std::to_string(g.size()) + " moduli");
  }
  if (options.n_points < 3) {
    throw std::invalid_argument(what + "n_points = " + std::to_string(options.n_points) +
                                "; need >= 3 (a line and its error)");
  }
  if (!(options.gamma0_min > 0.0)) {
    throw std::invalid_argument(what + "gamma0_min = " + fmt(options.gamma0_min) + "; need > 0");
  }
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < gamma0.size(); ++i) {
    if (!std::isfinite(gamma0[i]) || !(gamma0[i] > 0.0)) {
      throw std::invalid_argument(what + "gamma0[" + std::to_string(i) + "] = " + fmt(gamma0[i]) +
                                  "; need a finite gamma0 > 0");
    }
    if (!std::isfinite(g[i])) {
      throw std::invalid_argument(what + "G[" + std::to_string(i) + "] = " + fmt(g[i]) +
                                  " (gamma0 = " + fmt(gamma0[i]) + ") is not finite");
    }
    if (gamma0[i] >= options.gamma0_min * (1.0 - 1e-9)) candidates.push_back(i);
  }
  if (candidates.size() < options.n_points) {
    throw std::invalid_argument(what + std::to_string(candidates.size()) +
                                " amplitudes >= gamma0_min = " + fmt(options.gamma0_min) +
                                "; need " + std::to_string(options.n_points));
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](std::size_t a, std::size_t b) { return gamma0[a] < gamma0[b]; });
  candidates.resize(options.n_points);

  LinearLimit out;
  out.used = candidates;
  const double n = static_cast<double>(candidates.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i : candidates) {
    mx += gamma0[i];
    my += g[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i : candidates) {
    sxx += (gamma0[i] - mx) * (gamma0[i] - mx);
    sxy += (gamma0[i] - mx) * (g[i] - my);
  }
  if (!(sxx > 0.0)) {
    throw std::invalid_argument(what + "the " + std::to_string(candidates.size()) +
                                " smallest amplitudes are all gamma0 = " + fmt(mx) +
                                "; need at least two distinct values");
  }
  const double slope = sxy / sxx;
  const double intercept = my - slope * mx;
  double rss = 0.0, ss_mean = 0.0;
  for (std::size_t i : candidates) {
    const double e = g[i] - (intercept + slope * gamma0[i]);
    rss += e * e;
    ss_mean += (g[i] - my) * (g[i] - my);
  }
  const double s2 = rss / (n - 2.0);  // residual variance of the line
  const double slope_error = std::sqrt(s2 / sxx);

  if (std::abs(slope) <= options.significance * slope_error) {
    out.method = LinearLimitMethod::kPlateauMean;
    out.g_lin = my;
    out.uncertainty = std::sqrt(ss_mean / (n - 1.0) / n);
  } else {
    out.method = LinearLimitMethod::kLinearFit;
    out.g_lin = intercept;
    out.slope = slope;
    out.slope_error = slope_error;
    out.uncertainty = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
  }
  out.relative_drop = (out.g_lin - g[candidates.front()]) / out.g_lin;
  return out;
}

}  // namespace fj::analysis
