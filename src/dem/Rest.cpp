#include "dem/Rest.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dem/Observables.h"

namespace fj::dem {

RestMeasure measure_rest(const SystemState& s, const ContactLaw& law) {
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  RestMeasure m;
  double kinetic = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    kinetic += (p.px[i] * p.px[i] + p.py[i] * p.py[i]) / (2.0 * p.mass[i]);
  m.temperature = n ? kinetic / static_cast<double>(n) : 0.0;

  const std::vector<bool> rattler = rattlers(n, s.contacts, law.frictional());
  std::vector<double> fx(n, 0.0), fy(n, 0.0), torque(n, 0.0);
  double virial = 0.0, force_sum = 0.0;
  std::size_t network_contacts = 0;
  const double offset = s.box.reduced_offset();
  for (const Contact& c : s.contacts) {
    double dx = p.x[c.i] - p.x[c.j], dy = p.y[c.i] - p.y[c.j];
    Box::minimum_image(dx, dy, s.box.L, offset);
    const double r = std::sqrt(dx * dx + dy * dy);
    const double xi = 0.5 * (p.diameter[c.i] + p.diameter[c.j]) - r;
    if (!(xi > 0.0)) continue;
    const double nx = dx / r, ny = dy / r;
    double delta = c.delta;  // evaluate() with no velocity: the springs and the Coulomb limit
    const ContactForce f = evaluate(law, xi, 0.0, 0.0, delta, 0.0);
    const double Fx = f.fn * nx - f.ft * ny, Fy = f.fn * ny + f.ft * nx;
    fx[c.i] += Fx, fy[c.i] += Fy, fx[c.j] -= Fx, fy[c.j] -= Fy;
    torque[c.i] -= 0.5 * p.diameter[c.i] * f.ft;
    torque[c.j] -= 0.5 * p.diameter[c.j] * f.ft;
    virial += r * f.fn;
    if (rattler[c.i] || rattler[c.j]) continue;
    force_sum += f.fn;
    ++network_contacts;
    m.sliding += f.sliding;
  }
  m.pressure = virial / (2.0 * s.box.area());
  if (network_contacts == 0) return m;
  m.mean_contact_force = force_sum / static_cast<double>(network_contacts);
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (rattler[i]) continue;
    ++m.network;
    worst = std::max({worst, std::hypot(fx[i], fy[i]), std::fabs(torque[i]) / (0.5 * p.diameter[i])});
  }
  m.force_ratio = worst / m.mean_contact_force;
  return m;
}

RestClass classify(const RestMeasure& m, const RestCriteria& c) {
  if (!(m.temperature < c.temperature_threshold)) return RestClass::kMoving;
  if (m.pressure < c.pressure_floor) return RestClass::kUnjammed;
  return m.network > 0 && m.force_ratio <= c.force_tolerance ? RestClass::kBalanced
                                                             : RestClass::kMoving;
}

const char* to_string(RestClass c) {
  switch (c) {
    case RestClass::kMoving: return "moving";
    case RestClass::kBalanced: return "balanced";
    case RestClass::kUnjammed: return "unjammed";
  }
  return "?";
}

}  // namespace fj::dem
