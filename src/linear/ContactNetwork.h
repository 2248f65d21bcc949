#pragma once
// The contact network of a saved state as the linear response sees it (SPEC §7): rattlers
// removed (SPEC §4), the degrees of freedom of the kept disks, and every contact between two
// kept disks with its geometry and its static forces.
//
// Static forces: F_n = k_n xi (no dashpot: the state is at rest in the limit omega -> 0), and
// F_t = -k_t delta for a stuck contact. A contact slides when |k_t delta| >= mu k_n xi, the
// engine's own test with v_t = 0 (ContactLaw.h); its force sits at the Coulomb limit,
// F_t = mu k_n xi sign(-delta). `SlidingContacts::kAllStuck` gives every contact its tangential
// spring instead (its force stays the one the state holds), which is what a contact at the limit
// does under one sign of strain (SPEC §7, LAMMPS' rule). With kSliding, a disk none of whose
// contacts is stuck has no rotational stiffness: a strain's torque on it cannot be balanced, and
// it turns until a contact sticks again, so its contacts respond as stuck (`restuck`).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/ContactLaw.h"
#include "dem/SystemState.h"

namespace fj::linear {

enum class SlidingContacts {
  kSliding,   // as the state has them: at the Coulomb limit, no tangential spring
  kAllStuck,  // every frictional contact with its tangential spring
};

struct NetworkContact {
  std::uint32_t i, j;  // disk indices of the state, i < j
  double nx, ny;       // n = r_ij / r, r_ij = r_i - r_j (minimum image)
  double r, rx, ry;    // |r_ij| and its components
  double fn, ft;       // static forces: F_ij = fn n + ft t on i, t = (-n_y, n_x)
  bool sliding;        // responds as sliding: at the limit and SlidingContacts::kSliding
  double slip_sign;    // sign(-delta) of a sliding contact: F_t = mu kn xi slip_sign
};

struct ContactNetwork {
  std::size_t disks = 0;              // N of the state
  bool frictional = false;            // mu > 0: rotations are degrees of freedom
  std::vector<std::int64_t> kept_of;  // per disk: its index among the kept disks, or -1
  std::vector<std::uint32_t> kept;    // the kept disks, ascending
  std::vector<double> radius;         // d_i / 2 per disk of the state
  std::vector<NetworkContact> contacts;  // between kept disks, in the state's (i, j) order
  std::size_t sliding = 0;            // contacts at the Coulomb limit (before any treatment)
  std::size_t restuck = 0;            // of those, responding as stuck: their disk has no stuck one
  double L = 0.0;                     // box side; the area L^2 divides the stress

  std::size_t rattlers() const { return disks - kept.size(); }
  std::size_t dof_per_disk() const { return frictional ? 3 : 2; }
  std::size_t dofs() const { return dof_per_disk() * kept.size(); }
};

// The network of `state` under `law`. Contacts whose disks are out of reach in `state`
// (overlap <= 0) are an error: a saved state lists only touching pairs.
ContactNetwork contact_network(const dem::SystemState& state, const dem::ContactLaw& law,
                               SlidingContacts treatment = SlidingContacts::kSliding);

}  // namespace fj::linear
