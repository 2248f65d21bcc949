#include "dem/Observables.h"

#include <algorithm>
#include <cmath>

namespace fj::dem {

StressTensor stress(const StepSample& s, double L) {
  const double a = -1.0 / (L * L);
  return {a * (s.wxx + s.kxx), a * (s.wxy + s.kxy), a * (s.wyx + s.kxy), a * (s.wyy + s.kyy)};
}

namespace {

struct RattlerRemoval {
  std::vector<bool> removed;  // per disk
  std::size_t live_contacts;  // contacts between two kept disks
};

RattlerRemoval remove_rattlers(std::size_t n, const std::vector<Contact>& contacts,
                               bool frictional) {
  const std::size_t min_contacts = frictional ? 2 : 3;
  std::vector<std::size_t> degree(n, 0);
  std::vector<std::vector<std::size_t>> incident(n);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    ++degree[contacts[c].i];
    ++degree[contacts[c].j];
    incident[contacts[c].i].push_back(c);
    incident[contacts[c].j].push_back(c);
  }
  std::vector<bool> removed(n, false), dead(contacts.size(), false);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < n; ++i)
    if (degree[i] < min_contacts) {
      removed[i] = true;
      queue.push_back(i);
    }
  std::size_t live = contacts.size();
  while (!queue.empty()) {
    const std::size_t i = queue.back();
    queue.pop_back();
    for (std::size_t c : incident[i]) {
      if (dead[c]) continue;
      dead[c] = true;
      --live;
      const std::size_t j = contacts[c].i == i ? contacts[c].j : contacts[c].i;
      if (--degree[j] < min_contacts && !removed[j]) {
        removed[j] = true;
        queue.push_back(j);
      }
    }
  }
  return {std::move(removed), live};
}

}  // namespace

Coordination coordination(std::size_t n, const std::vector<Contact>& contacts, bool frictional) {
  const RattlerRemoval r = remove_rattlers(n, contacts, frictional);
  const auto rattlers = static_cast<std::size_t>(std::count(r.removed.begin(), r.removed.end(), true));
  const std::size_t kept = n - rattlers;
  Coordination z;
  z.raw = n ? 2.0 * static_cast<double>(contacts.size()) / static_cast<double>(n) : 0.0;
  z.without_rattlers =
      kept ? 2.0 * static_cast<double>(r.live_contacts) / static_cast<double>(kept) : 0.0;
  z.rattlers = rattlers;
  return z;
}

std::vector<bool> rattlers(std::size_t n, const std::vector<Contact>& contacts, bool frictional) {
  return remove_rattlers(n, contacts, frictional).removed;
}

double overlap(const SystemState& s, std::uint32_t i, std::uint32_t j) {
  const Particles& p = s.particles;
  double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
  s.box.minimum_image(dx, dy);
  return 0.5 * (p.diameter[i] + p.diameter[j]) - std::sqrt(dx * dx + dy * dy);
}

double max_overlap(const SystemState& s) {
  double worst = 0.0;
  for (const Contact& c : s.contacts) worst = std::max(worst, overlap(s, c.i, c.j));
  return worst;
}

}  // namespace fj::dem
