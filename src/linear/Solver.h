#pragma once
// Which solver a static response used (LinearSolve.h tries them in this order). Its own header,
// so that the response's readers (the linear artifact, the fits, the report) need not include
// Eigen.

#include <string>

namespace fj::linear {

enum class Solver {
  kNone = 0,      // nothing solved
  kIterative = 1, // preconditioned BiCGSTAB
  kLU = 2,        // sparse LU
  kQR = 3,        // least squares by rank-revealing QR
};

std::string to_string(Solver solver);

}  // namespace fj::linear
