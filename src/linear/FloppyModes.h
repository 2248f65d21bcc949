#pragma once
// Floppy modes of a contact network (SPEC §7): motions of the kept disks that leave every
// contact constraint unchanged to first order, without prestress. The constraints are the
// compatibility matrix C: per contact its normal row (d xi = 0) and, when it is frictional and
// stuck, its tangential row (d delta = 0); a sliding contact constrains only its normal.
//
//   floppy modes    = dofs - 2 - rank(C)    (the 2 global translations are trivial)
//   self-stresses   = constraints - rank(C)  (Maxwell: floppy - self-stresses = dofs - 2 - constraints)
//   shear is floppy = the affine strain column lies in the span of C, rank([C | c_gamma]) = rank(C):
//                     some motion of the disks follows the strain without deforming a contact,
//                     so the network carries no shear stress (G = 0: the state is unjammed).
//
// The ranks come from a sparse rank-revealing QR (Eigen's SparseQR with COLAMD; its threshold
// below). They are numerical ranks of a matrix with O(1) entries, whose non-zero singular values
// in a disordered packing are far above the threshold.

#include <cstddef>

#include "linear/ContactNetwork.h"

namespace fj::linear {

struct FloppyCount {
  std::size_t dofs = 0;         // of the kept disks, before pinning
  std::size_t constraints = 0;  // rows of C
  std::size_t rank = 0;
  std::size_t floppy_modes = 0;
  std::size_t self_stresses = 0;
  bool shear_floppy = false;
};

FloppyCount floppy_modes(const ContactNetwork& net);

}  // namespace fj::linear
