#include "analysis/JammingPoint.h"
#include "analysis/Format.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace fj::analysis {
JammingPointResult find_jamming_point(std::span<const double> grid,
                                      const std::function<double(double)>& g_of_phi,
                                      const JammingScanOptions& options) {
  const std::string what = "find_jamming_point: ";
  if (grid.empty()) throw std::invalid_argument(what + "empty phi grid");
  if (!g_of_phi) throw std::invalid_argument(what + "no G(phi) function");
  if (!std::isfinite(options.g_threshold)) {
    throw std::invalid_argument(what + "G_th = " + fmt(options.g_threshold) + " is not finite");
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!std::isfinite(grid[i])) {
      throw std::invalid_argument(what + "phi[" + std::to_string(i) + "] is not finite");
    }
    if (i > 0 && !(grid[i] > grid[i - 1])) {
      throw std::invalid_argument(what + "phi grid not strictly increasing: phi[" +
                                  std::to_string(i - 1) + "] = " + fmt(grid[i - 1]) + ", phi[" +
                                  std::to_string(i) + "] = " + fmt(grid[i]));
    }
  }
  const std::size_t n = grid.size();
  const std::size_t stride =
      options.coarse_stride > 0
          ? options.coarse_stride
          : static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));

  JammingPointResult result;
  std::vector<std::optional<double>> cache(n);
  auto above = [&](std::size_t i, ScanPhase phase) {
    if (!cache[i]) {
      const double g = g_of_phi(grid[i]);
      if (!std::isfinite(g)) {
        throw std::runtime_error(what + "G(phi = " + fmt(grid[i]) + ") = " + fmt(g) +
                                 " is not finite");
      }
      cache[i] = g;
      result.trials.push_back({i, grid[i], g, phase});
    }
    return *cache[i] > options.g_threshold;
  };

  // 1. Coarse scan.
  std::optional<std::size_t> hi;
  std::optional<std::size_t> lo;  // last coarse index at or below G_th
  for (std::size_t i = 0;; i = std::min(i + stride, n - 1)) {
    if (above(i, ScanPhase::kCoarse)) {
      hi = i;
      break;
    }
    lo = i;
    if (i == n - 1) break;
  }
  if (!hi) {
    result.message = "G <= G_th = " + fmt(options.g_threshold) + " at every phi tried (up to " +
                     fmt(grid[n - 1]) + "): phi_c is not on the grid";
    return result;
  }

  // 2. Fine scan inside the bracket (lo, hi).
  std::size_t ic = *hi;
  if (lo) {
    for (std::size_t i = *lo + 1; i < *hi; ++i) {
      if (above(i, ScanPhase::kFine)) {
        ic = i;
        break;
      }
    }
  }
  result.found = true;
  result.index = ic;
  result.phi_c = grid[ic];
  result.at_grid_start = ic == 0;

  // 3. Confirm the step above phi_c.
  result.step_confirmed = true;
  std::string failures;
  for (std::size_t i = ic + 1; i < n && i <= ic + options.confirm_above; ++i) {
    if (!above(i, ScanPhase::kConfirm)) {
      result.step_confirmed = false;
      failures += (failures.empty() ? "" : ", ") + fmt(grid[i]);
    }
  }
  result.message = "phi_c = " + fmt(result.phi_c) + " after " +
                   std::to_string(result.trials.size()) + " evaluations";
  if (result.at_grid_start) {
    result.message += "; G > G_th already at the first grid point, the transition may lie below";
  }
  if (!result.step_confirmed) {
    result.message += "; G fell to <= G_th again above phi_c (at phi = " + failures +
                      "): G(phi) is not a monotone step here";
  }
  return result;
}

double phi_c_grid_error(std::span<const double> grid, std::size_t index) {
  if (index >= grid.size()) throw std::invalid_argument("phi_c_grid_error: index past the grid");
  if (grid.size() < 2) return std::nan("");
  const double step = index > 0 ? grid[index] - grid[index - 1] : grid[1] - grid[0];
  return step / std::sqrt(12.0);
}

}  // namespace fj::analysis
