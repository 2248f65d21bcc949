#include "dem/SpatialOrder.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fj::dem {

SystemState sorted_by_cells(const SystemState& s, double cell) {
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  const double L = s.box.L;
  const auto cells = static_cast<std::size_t>(std::max(1.0, std::floor(L / cell)));
  const double width = L / static_cast<double>(cells);
  auto index = [&](double v) {
    const auto c = static_cast<std::ptrdiff_t>(std::floor((v + 0.5 * L) / width));
    return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(c, 0, static_cast<std::ptrdiff_t>(cells) - 1));
  };
  std::vector<std::size_t> key(n), order(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = index(p.y[i]) * cells + index(p.x[i]);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });

  SystemState out = s;
  Particles& q = out.particles;
  std::vector<std::uint32_t> new_index(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    new_index[i] = static_cast<std::uint32_t>(k);
    q.x[k] = p.x[i];
    q.y[k] = p.y[i];
    q.px[k] = p.px[i];
    q.py[k] = p.py[i];
    q.spin[k] = p.spin[i];
    q.diameter[k] = p.diameter[i];
    q.mass[k] = p.mass[i];
    q.inertia[k] = p.inertia[i];
  }
  for (Contact& c : out.contacts) {
    const std::uint32_t a = new_index[c.i], b = new_index[c.j];
    c.i = std::min(a, b);
    c.j = std::max(a, b);
  }
  std::sort(out.contacts.begin(), out.contacts.end(), [](const Contact& a, const Contact& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return out;
}

}  // namespace fj::dem
