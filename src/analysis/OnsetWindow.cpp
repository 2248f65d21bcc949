#include "analysis/OnsetWindow.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace fj::analysis {

OnsetWindow onset_window(std::span<const double> phi, std::span<const double> g, double g_th) {
  if (phi.size() != g.size()) throw std::invalid_argument("onset_window: phi and G differ in length");
  std::vector<std::size_t> order(phi.size());
  std::iota(order.begin(), order.end(), 0);
  for (double p : phi)
    if (!std::isfinite(p)) throw std::invalid_argument("onset_window: a non-finite phi");
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return phi[a] < phi[b]; });
  auto above = [&](std::size_t i) { return std::isfinite(g[i]) && g[i] > g_th; };
  OnsetWindow w;
  const auto first = std::find_if(order.begin(), order.end(), above);
  if (first == order.end()) return w;
  w.first = phi[*first];
  // The steady onset: one past the last state not above G_th (none after the first: a step).
  const auto last_below = std::find_if_not(order.rbegin(), order.rend(), above);
  if (last_below == order.rend() ||
      std::distance(order.begin(), last_below.base()) <= std::distance(order.begin(), first)) {
    w.steady = w.first;
    return w;
  }
  const auto steady = last_below.base();  // one past the last state below
  if (steady != order.end()) w.steady = phi[*steady];  // else the last saved state is below
  for (auto it = first; it != steady; ++it) {
    ++w.states;
    if (above(*it)) ++w.above;
  }
  return w;
}

}  // namespace fj::analysis
