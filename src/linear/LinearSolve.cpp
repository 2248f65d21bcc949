#include "linear/LinearSolve.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>
#include <Eigen/SPQRSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <cmath>

namespace fj::linear {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The preconditioner of step 1: LDL^T of the symmetric part of the matrix it is given.
class SymmetricPartLDLT {
 public:
  SymmetricPartLDLT() = default;
  template <typename Matrix>
  explicit SymmetricPartLDLT(const Matrix& k) {
    compute(k);
  }
  template <typename Matrix>
  SymmetricPartLDLT& analyzePattern(const Matrix&) { return *this; }
  template <typename Matrix>
  SymmetricPartLDLT& factorize(const Matrix& k) { return compute(k); }
  template <typename Matrix>
  SymmetricPartLDLT& compute(const Matrix& k) {
    const SparseMatrix symmetric = 0.5 * (SparseMatrix(k) + SparseMatrix(k.transpose()));
    ldlt_.compute(symmetric);
    return *this;
  }
  template <typename Rhs>
  Eigen::VectorXd solve(const Rhs& b) const { return ldlt_.solve(b); }
  Eigen::ComputationInfo info() const { return ldlt_.info(); }

 private:
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
};

double relative_residual(const SparseMatrix& k, const Eigen::VectorXd& q, const Eigen::VectorXd& b) {
  const double norm_b = b.norm();
  const double r = (k * q - b).norm();
  return norm_b > 0.0 ? r / norm_b : r;
}

bool take(Solution& s, const SparseMatrix& k, const Eigen::VectorXd& b, Eigen::VectorXd q,
          Solver solver, double max_residual) {
  s.q = std::move(q);
  s.solver = solver;
  s.residual = relative_residual(k, s.q, b);
  s.exact = s.residual <= max_residual && s.q.allFinite();
  if (!s.exact)
    s.message += (s.message.empty() ? "" : "; ") + to_string(solver) + ": relative residual " +
                 std::to_string(s.residual);
  return s.exact;
}

}  // namespace

std::string to_string(Solver solver) {
  switch (solver) {
    case Solver::kNone:
      return "none";
    case Solver::kIterative:
      return "BiCGSTAB";
    case Solver::kLU:
      return "sparse LU";
    case Solver::kQR:
      return "least-squares QR";
  }
  return "?";
}

Solution solve_stiffness(const SparseMatrix& k, const Eigen::VectorXd& b, bool singular_allowed,
                         double max_residual) {
  Solution s;
  {
    Eigen::BiCGSTAB<SparseMatrix, SymmetricPartLDLT> iterative;
    iterative.setTolerance(1e-14);
    iterative.setMaxIterations(200);
    iterative.compute(k);
    if (iterative.preconditioner().info() == Eigen::Success &&
        take(s, k, b, iterative.solve(b), Solver::kIterative, max_residual))
      return s;
  }
  {
    Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
    lu.compute(k);
    if (lu.info() == Eigen::Success) {
      if (take(s, k, b, lu.solve(b), Solver::kLU, max_residual)) return s;
    } else {
      s.message += "; sparse LU failed: " + lu.lastErrorMessage();
    }
  }
  if (singular_allowed) {
    Eigen::SPQR<SparseMatrix> qr;
    qr.compute(k);
    if (qr.info() == Eigen::Success) {
      take(s, k, b, qr.solve(b), Solver::kQR, max_residual);
    } else {
      s.message += "; least-squares QR failed";
    }
  }
  return s;
}

}  // namespace fj::linear
