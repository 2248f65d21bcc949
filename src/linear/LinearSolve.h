#pragma once
// Solving K q = b for the non-symmetric stiffness matrix (StiffnessMatrix.h), fastest first:
//
//   1. BiCGSTAB preconditioned by the LDL^T factorisation of K's symmetric part (K + K^T)/2.
//      K departs from symmetry only by the prestress of the tangential forces, F_t / r, and by
//      the sliding contacts, so a few iterations reach the rounding floor (5x faster than a
//      sparse LU at N = 4000: docs/linear.md).
//   2. Sparse LU (Eigen's SparseLU, COLAMD), when 1 does not reach `max_residual`.
//   3. With floppy modes (K singular): the least-squares solution of a rank-revealing QR
//      (SuiteSparseQR). Exact when the floppy modes are not driven by b.
//
// All three are sequential and deterministic: the same bits for the same K and b.

#include <Eigen/SparseCore>

#include <string>

#include "linear/Solver.h"

namespace fj::linear {

struct Solution {
  Eigen::VectorXd q;
  Solver solver = Solver::kNone;
  double residual = 0.0;  // |K q - b| / |b|
  bool exact = false;     // residual <= max_residual
  std::string message;    // what failed on the way
};

// `singular_allowed`: K has floppy modes, so step 3 may be taken.
Solution solve_stiffness(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b,
                         bool singular_allowed, double max_residual);

}  // namespace fj::linear
