#include "linear/FloppyModes.h"

#include <Eigen/SPQRSupport>
#include <Eigen/SparseCholesky>

#include <stdexcept>
#include <vector>

#include "linear/ContactRows.h"

namespace fj::linear {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// C without the pinned translation (the first kept disk's two columns, which the other columns
// span through the global translations), and the strain column c_gamma.
struct Compatibility {
  SparseMatrix c;
  Eigen::VectorXd strain;
};

Compatibility compatibility(const ContactNetwork& net) {
  const std::size_t per = net.dof_per_disk();
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<std::pair<std::size_t, double>> strain;
  std::size_t row = 0;
  const dem::ContactLaw unit{};  // the rows of C do not depend on the springs
  for (const NetworkContact& c : net.contacts) {
    const ContactRows k = contact_rows(c, unit, net.radius[c.i], net.radius[c.j], net.L);
    const bool tangential = net.frictional && !c.sliding;
    for (const Row* r : {&k.normal, &k.tangential}) {
      if (r == &k.tangential && !tangential) continue;
      for (std::size_t l = 0; l < kStrain; ++l) {
        const std::size_t d = l % 3;
        if ((d == 2 && !net.frictional) || (*r)[l] == 0.0) continue;
        const std::uint32_t disk = l < 3 ? c.i : c.j;
        const std::size_t dof = per * static_cast<std::size_t>(net.kept_of[disk]) + d;
        if (dof < 2) continue;  // pinned
        entries.emplace_back(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(dof - 2),
                             (*r)[l]);
      }
      if ((*r)[kStrain] != 0.0) strain.emplace_back(row, (*r)[kStrain]);
      ++row;
    }
  }
  Compatibility out;
  out.c.resize(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(net.dofs() - 2));
  out.c.setFromTriplets(entries.begin(), entries.end());
  out.c.makeCompressed();
  out.strain = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(row));
  for (const auto& [r, v] : strain) out.strain[static_cast<Eigen::Index>(r)] = v;
  return out;
}

void count_from_rank(FloppyCount& f, std::size_t rank) {
  f.rank = rank;
  f.floppy_modes = f.dofs - 2 - std::min(rank, f.dofs - 2);
  f.self_stresses = f.constraints - std::min(rank, f.constraints);
}

// Fast path: C has full column rank when every pivot of the LDL^T of C^T C exceeds 1e-10 of the
// largest (ten orders of magnitude above the QR's threshold on the squared singular values), and
// the strain is then not floppy when the normal equations leave a residual > 1e-4 (the error of
// the normal equations is ~cond(C)^2 eps < 1e-6 there). Otherwise the QR decides.
bool certified_rigid(const Compatibility& k, FloppyCount& f) {
  const SparseMatrix normal = SparseMatrix(k.c.transpose()) * k.c;
  const Eigen::SimplicialLDLT<SparseMatrix> ldlt(normal);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd d = ldlt.vectorD();
  if (!(d.minCoeff() > 1e-10 * d.maxCoeff())) return false;
  const double norm = k.strain.norm();
  double residual = 0.0;
  if (norm > 0.0) {
    const Eigen::VectorXd q = ldlt.solve(-(k.c.transpose() * k.strain));
    residual = (k.c * q + k.strain).norm() / norm;
  }
  if (!(residual > 1e-4)) return false;
  count_from_rank(f, static_cast<std::size_t>(k.c.cols()));  // rank of C' = dofs - 2
  f.shear_residual = residual;
  f.shear_floppy = false;
  return true;
}

// One rank-revealing QR (SuiteSparseQR, its default tolerance 20 (m + n) eps max_j |c_j|) of the
// tall C: its rank, and the least-squares residual of the strain column, the part of Q^T c_gamma
// beyond the rank.
void count_by_qr(const Compatibility& k, FloppyCount& f) {
  Eigen::SPQR<SparseMatrix> qr;
  qr.compute(k.c);
  if (qr.info() != Eigen::Success) throw std::runtime_error("SuiteSparseQR failed on C");
  count_from_rank(f, static_cast<std::size_t>(qr.rank()));
  const double norm = k.strain.norm();
  if (norm == 0.0) {
    f.shear_residual = 0.0;
  } else {
    const Eigen::VectorXd y = qr.matrixQ().transpose() * k.strain;
    f.shear_residual = y.tail(y.size() - qr.rank()).norm() / norm;
  }
  f.shear_floppy = f.shear_residual < kShearFloppyResidual;
}

FloppyCount count(const ContactNetwork& net, bool fast) {
  FloppyCount f;
  f.dofs = net.dofs();
  if (net.kept.size() < 2) {  // nothing is left to carry a stress
    f.shear_floppy = true;
    f.shear_residual = 0.0;
    return f;
  }
  const Compatibility k = compatibility(net);
  f.constraints = static_cast<std::size_t>(k.c.rows());
  if (f.constraints == 0) {
    count_from_rank(f, 0);
    f.shear_floppy = true;
    return f;
  }
  if (!fast || !certified_rigid(k, f)) count_by_qr(k, f);
  return f;
}

}  // namespace

FloppyCount floppy_modes(const ContactNetwork& net) { return count(net, true); }
FloppyCount floppy_modes_by_qr(const ContactNetwork& net) { return count(net, false); }

}  // namespace fj::linear
