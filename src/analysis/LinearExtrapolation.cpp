#include "analysis/LinearExtrapolation.h"
#include "analysis/LineFit.h"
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
  std::vector<double> x, y;
  for (std::size_t i : candidates) {
    x.push_back(gamma0[i]);
    y.push_back(g[i]);
  }
  const double n = static_cast<double>(candidates.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= n;
  my /= n;
  if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) {
    throw std::invalid_argument(what + "the " + std::to_string(candidates.size()) +
                                " smallest amplitudes are all gamma0 = " + fmt(mx) +
                                "; need at least two distinct values");
  }
  const LineFit line = fit_line(x, y);

  if (std::abs(line.slope) <= options.significance * line.slope_error) {
    double ss_mean = 0.0;
    for (double v : y) ss_mean += (v - my) * (v - my);
    out.method = LinearLimitMethod::kPlateauMean;
    out.g_lin = my;
    out.uncertainty = std::sqrt(ss_mean / (n - 1.0) / n);
  } else {
    out.method = LinearLimitMethod::kLinearFit;
    out.g_lin = line.intercept;
    out.slope = line.slope;
    out.slope_error = line.slope_error;
    out.uncertainty = line.intercept_error;
  }
  out.relative_drop = (out.g_lin - g[candidates.front()]) / out.g_lin;
  return out;
}

}  // namespace fj::analysis
