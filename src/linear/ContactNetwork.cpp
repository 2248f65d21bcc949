#include "linear/ContactNetwork.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/Observables.h"

namespace fj::linear {

ContactNetwork contact_network(const dem::SystemState& state, const dem::ContactLaw& law,
                               SlidingContacts treatment) {
  const dem::Particles& p = state.particles;
  ContactNetwork net;
  net.disks = p.size();
  net.frictional = law.frictional();
  net.L = state.box.L;
  net.radius.resize(net.disks);
  for (std::size_t i = 0; i < net.disks; ++i) net.radius[i] = 0.5 * p.diameter[i];

  const std::vector<bool> rattler = dem::rattlers(net.disks, state.contacts, net.frictional);
  net.kept_of.assign(net.disks, -1);
  for (std::size_t i = 0; i < net.disks; ++i)
    if (!rattler[i]) {
      net.kept_of[i] = static_cast<std::int64_t>(net.kept.size());
      net.kept.push_back(static_cast<std::uint32_t>(i));
    }

  for (const dem::Contact& c : state.contacts) {
    if (rattler[c.i] || rattler[c.j]) continue;
    double dx = p.x[c.i] - p.x[c.j], dy = p.y[c.i] - p.y[c.j];
    state.box.minimum_image(dx, dy);
    const double r2 = dx * dx + dy * dy, reach = net.radius[c.i] + net.radius[c.j];
    const double r = std::sqrt(r2);
    // In contact as the engine decides it (PairForces.h: r^2 < reach^2). A minimiser leaves
    // pairs touching to the last bit, where reach - r rounds to 0: a contact of no force.
    const double xi = std::max(0.0, reach - r);
    if (!(r2 < reach * reach) || !(r > 0.0))
      throw std::invalid_argument("the state lists a contact (" + std::to_string(c.i) + ", " +
                                  std::to_string(c.j) + ") whose disks do not overlap");
    NetworkContact k{};
    k.i = c.i;
    k.j = c.j;
    k.r = r;
    k.rx = dx;
    k.ry = dy;
    k.nx = dx / r;
    k.ny = dy / r;
    k.fn = law.kn * xi;
    // The engine's stick test at rest: stuck while |-kt delta| < mu kn xi.
    const double limit = law.mu * law.kn * xi;
    const bool at_limit = net.frictional && !(std::fabs(law.kt * c.delta) < limit);
    net.sliding += at_limit ? 1 : 0;
    k.sliding = at_limit && treatment == SlidingContacts::kSliding;
    k.slip_sign = std::copysign(1.0, -c.delta);
    // The force the state holds, whatever the treatment: at the limit for a contact there.
    k.ft = !net.frictional ? 0.0 : (at_limit ? limit * k.slip_sign : -law.kt * c.delta);
    net.contacts.push_back(k);
  }
  // A disk none of whose contacts is stuck has no rotational stiffness, and the torque that a
  // strain puts on it cannot be balanced: it turns until a contact sticks again. Its contacts
  // respond as stuck (counted in `restuck`).
  if (net.frictional && treatment == SlidingContacts::kSliding) {
    std::vector<std::size_t> stuck(net.disks, 0);
    for (const NetworkContact& c : net.contacts)
      for (std::uint32_t d : {c.i, c.j}) stuck[d] += c.sliding ? 0 : 1;
    for (NetworkContact& c : net.contacts)
      if (c.sliding && (stuck[c.i] == 0 || stuck[c.j] == 0)) {
        c.sliding = false;
        ++net.restuck;
      }
  }
  return net;
}

}  // namespace fj::linear
