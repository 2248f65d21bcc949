#pragma once
// Mechanical rest of a state (SPEC §4, "At rest, not just cold"; docs/rest.md).
//
// Near phi_c a packing creeps with T ~ 1e-10: each disk moves so slowly that its dashpots carry
// a force as large as its contact forces, so T < T_th says nothing about equilibrium there, and
// neither does the net force *with* the dashpots (a creeping disk is balanced by them). What
// does is the net *static* force: the springs and the Coulomb limits alone, velocities set to
// zero. A state is at rest when, on the disks of its contact network (rattlers removed as in
// coordination()), that force and the torque are a small fraction of the mean contact force.
// A state whose pressure is below a floor is unjammed: nothing left to balance.

#include <cstddef>

#include "dem/ContactLaw.h"
#include "dem/SystemState.h"

namespace fj::dem {

struct RestCriteria {
  double temperature_threshold = 1e-8;  // T_th, in k_n d0^2
  double force_tolerance = 1e-3;        // largest static force (or torque / radius) on a network
                                        // disk, in units of the network's mean contact force
  double pressure_floor = 1e-8;         // below it (k_n / d0 in 2D) the state is unjammed
};

struct RestMeasure {
  double temperature = 0.0;
  double pressure = 0.0;            // the contact (virial) pressure, k_n xi only
  double mean_contact_force = 0.0;  // mean elastic normal force k_n xi over network contacts
  double force_ratio = 0.0;         // max over network disks of max(|F|, |torque| / r) / mean
  std::size_t network = 0;          // disks of the network (non-rattlers)
  std::size_t sliding = 0;          // network contacts at the Coulomb limit (static forces)
};

// The static forces of `state` under `law` (velocities ignored) and its temperature.
RestMeasure measure_rest(const SystemState& state, const ContactLaw& law);

enum class RestClass { kMoving, kBalanced, kUnjammed };

// kUnjammed: cold and P < floor; kBalanced: cold, a network, and force_ratio <= tolerance;
// kMoving otherwise (overlapping disks without a network are still moving apart).
RestClass classify(const RestMeasure& m, const RestCriteria& c);
inline bool at_rest(const RestMeasure& m, const RestCriteria& c) {
  return classify(m, c) != RestClass::kMoving;
}

const char* to_string(RestClass c);

}  // namespace fj::dem
