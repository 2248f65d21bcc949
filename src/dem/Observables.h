#pragma once
// Observables of SPEC §3-§4, from a step's sample or from a state.
//
// Stress sign convention: sigma_ab = -(1/L^2) [ sum_contacts r_ij,a F_ij,b + sum_i p_a p_b / m ],
// tension positive, so the pressure P = -(sigma_xx + sigma_yy)/2 is positive in a jammed packing
// and sigma_xy is the paper's shear stress sigma(t) (S17).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/Simulation.h"
#include "dem/SystemState.h"

namespace fj::dem {

struct StressTensor {
  double xx, xy, yx, yy;  // xy couples to the shear rate in the paper's sigma; yx to the work
  double pressure() const { return -0.5 * (xx + yy); }
};

StressTensor stress(const StepSample& s, double L);
inline double shear_stress(const StepSample& s, double L) { return stress(s, L).xy; }

// Kinetic temperature T = sum_i p_i^2 / (2 m_i N) (translational, as in SPEC §1).
inline double temperature(const StepSample& s, std::size_t n) {
  return s.kinetic_translational / static_cast<double>(n);
}
inline double elastic_energy(const StepSample& s) {
  return s.elastic_normal + s.elastic_tangential;
}
inline double sliding_fraction(const StepSample& s) {
  return s.contacts ? static_cast<double>(s.sliding) / static_cast<double>(s.contacts) : 0.0;
}

struct Coordination {
  double raw;                 // 2 N_c / N
  double without_rattlers;    // 2 N_c' / N' after iterative rattler removal
  std::size_t rattlers;       // N - N'
};

// Rattlers are removed iteratively: a disk with fewer than 3 contacts (mu = 0) or fewer than 2
// (mu > 0) is removed with its contacts, until none is left. Z = 0 when nothing remains.
Coordination coordination(std::size_t n, const std::vector<Contact>& contacts, bool frictional);
// The same removal, as a mask: true for every rattler (the linear response drops them too).
std::vector<bool> rattlers(std::size_t n, const std::vector<Contact>& contacts, bool frictional);
inline Coordination coordination(const SystemState& s, bool frictional) {
  return coordination(s.particles.size(), s.contacts, frictional);
}

// Overlap (d_i + d_j)/2 - |r_ij| of disks i and j (minimum image; negative when apart).
double overlap(const SystemState& s, std::uint32_t i, std::uint32_t j);
// Largest overlap over the contacts of a state; 0 without contacts.
double max_overlap(const SystemState& s);

}  // namespace fj::dem
