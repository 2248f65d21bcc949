#pragma once
// The linear system of a contact network under a small strain gamma (SPEC §7): the stiffness K
// with q the non-affine displacements (and rotations when mu > 0) of the kept disks, such that
// the forces and torques change by dF = -K q + gamma b, and the shear stress by
// d sigma_xy = stress . q + gamma affine_modulus. Equilibrium of the non-affine part is K q = b
// (gamma = 1), and G = affine_modulus + stress . q.
//
// Unknowns: disk a of the kept ones has (u_x, u_y) at 2a, 2a + 1 (mu = 0) or (u_x, u_y, theta) at
// 3a..3a + 2 (mu > 0); the translation of the first kept disk is pinned (the two global
// translations) and its two unknowns are left out, so unknown = dof - 2. K is not symmetric when
// tangential forces are non-zero (the F_t/r term and the d_i/2 lever arms).

#include <Eigen/SparseCore>

#include <cstddef>

#include "dem/ContactLaw.h"
#include "linear/ContactNetwork.h"

namespace fj::linear {

struct StiffnessSystem {
  Eigen::SparseMatrix<double> K;  // unknowns x unknowns, compressed column storage
  Eigen::VectorXd b;              // the force and torque change of a unit affine strain
  Eigen::VectorXd stress;         // d sigma_xy / d q
  double affine_modulus = 0.0;    // d sigma_xy / d gamma at q = 0
};

// Empty when the network has fewer than two kept disks.
StiffnessSystem stiffness_system(const ContactNetwork& net, const dem::ContactLaw& law);

// The unknown of dof `d` of kept disk `a`, or -1 for the pinned translation.
inline std::ptrdiff_t unknown_of(const ContactNetwork& net, std::size_t a, std::size_t d) {
  if (a == 0 && d < 2) return -1;
  return static_cast<std::ptrdiff_t>(net.dof_per_disk() * a + d) - 2;
}

}  // namespace fj::linear
