#pragma once
// Floppy modes of a contact network (SPEC §7): motions of the kept disks that leave every
// contact constraint unchanged to first order, without prestress. The constraints are the
// compatibility matrix C: per contact its normal row (d xi = 0) and, when it is frictional and
// stuck, its tangential row (d delta = 0); a sliding contact constrains only its normal.
//
//   floppy modes    = dofs - 2 - rank(C)    (the 2 global translations are trivial)
//   self-stresses   = constraints - rank(C)  (Maxwell: floppy - self-stresses = dofs - 2 - constraints)
//   shear is floppy = the affine strain column c_gamma lies in the span of C: some motion of the
//                     disks follows the strain without deforming a contact, so the network
//                     carries no shear stress (G = 0: the state is unjammed). Tested by the
//                     least-squares residual min |C q + c_gamma| / |c_gamma| < 1e-8.
//
// Both come from one sparse rank-revealing QR of C (SuiteSparseQR, its default tolerance
// 20 (m + n) eps max_j |c_j|): numerical ranks of a matrix with O(1) entries. A network with no
// constraint at all has every motion floppy. Most jammed states skip the QR: an LDL^T of C^T C
// whose pivots are all far from zero certifies full rank 3x faster (FloppyModes.cpp; the tests
// check that both give the same counts on real packings).

#include <cstddef>

#include "linear/ContactNetwork.h"

namespace fj::linear {

struct FloppyCount {
  std::size_t dofs = 0;         // of the kept disks, before pinning
  std::size_t constraints = 0;  // rows of C
  std::size_t rank = 0;
  std::size_t floppy_modes = 0;
  std::size_t self_stresses = 0;
  double shear_residual = 1.0;  // min |C q + c_gamma| / |c_gamma|
  bool shear_floppy = false;
};

inline constexpr double kShearFloppyResidual = 1e-8;

FloppyCount floppy_modes(const ContactNetwork& net);
FloppyCount floppy_modes_by_qr(const ContactNetwork& net);  // always by the QR

}  // namespace fj::linear
