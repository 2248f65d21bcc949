#include "protocol/RestCheck.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "dem/Observables.h"

namespace fj::protocol {

namespace {

RestCheckSide describe(const dem::SystemState& s, const dem::ContactLaw& law,
                       const linear::StaticOptions& solve) {
  RestCheckSide side;
  const linear::StaticResult r = linear::static_response(s, law, solve);
  side.status = r.response.status;
  side.g = r.response.g;
  side.g_stuck = r.all_stuck.g;
  side.sliding = r.sliding;
  side.rest = dem::measure_rest(s, law);
  side.z = dem::coordination(s, law.frictional()).without_rattlers;
  return side;
}

double relative_change(double before, double after) {
  if (before == 0.0 && after == 0.0) return 0.0;
  return (after - before) / std::fabs(before);
}

// The network contacts of a state (both disks non-rattlers), as (i, j) pairs, and their mean
// overlap.
struct Network {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::vector<bool> rattler;
  double mean_overlap = 0.0;
};

Network network_of(const dem::SystemState& s, bool frictional) {
  Network n;
  n.rattler = dem::rattlers(s.particles.size(), s.contacts, frictional);
  double sum = 0.0;
  for (const dem::Contact& k : s.contacts) {
    if (n.rattler[k.i] || n.rattler[k.j]) continue;
    n.pairs.emplace(k.i, k.j);
    sum += dem::overlap(s, k.i, k.j);
  }
  if (!n.pairs.empty()) n.mean_overlap = sum / static_cast<double>(n.pairs.size());
  return n;
}

void compare_networks(const dem::SystemState& a, const dem::SystemState& b, bool frictional,
                      RestCheck& c) {
  const Network na = network_of(a, frictional), nb = network_of(b, frictional);
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    if (na.rattler[i]) continue;
    double dx = b.particles.x[i] - a.particles.x[i], dy = b.particles.y[i] - a.particles.y[i];
    b.box.minimum_image(dx, dy);
    c.max_displacement = std::max(c.max_displacement, std::hypot(dx, dy));
  }
  // One side's pairs missing on the other: their overlap where they exist, in that side's mean.
  const auto missing = [&](const Network& from, const Network& to, const dem::SystemState& s,
                           std::size_t& count) {
    for (const auto& [i, j] : from.pairs) {
      if (to.pairs.count({i, j})) continue;
      ++count;
      if (from.mean_overlap > 0.0)
        c.changed_overlap = std::max(c.changed_overlap, dem::overlap(s, i, j) / from.mean_overlap);
    }
  };
  missing(nb, na, b, c.contacts_made);
  missing(na, nb, a, c.contacts_broken);
}

}  // namespace

double RestCheck::g_change() const { return relative_change(before.g, after.g); }

double RestCheck::g_stuck_change() const {
  return relative_change(before.g_stuck, after.g_stuck);
}

bool RestCheck::kept(double rtol) const {
  return before.status == after.status && std::fabs(g_change()) <= rtol;
}

RestCheck check_rest(const dem::SystemState& state, const dem::ContactLaw& law,
                     const dem::IntegratorSettings& integrator, double time,
                     const linear::StaticOptions& solve, const dem::RelaxSettings& relax) {
  RestCheck c;
  c.before = describe(state, law, solve);
  dem::Simulation sim(state, law, dem::ShearProtocol{}, integrator);
  dem::relax_for(sim, relax, time);
  const dem::SystemState end = sim.state();
  c.after = describe(end, law, solve);
  compare_networks(state, end, law.frictional(), c);
  return c;
}

}  // namespace fj::protocol
