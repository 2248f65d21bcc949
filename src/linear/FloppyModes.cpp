#include "linear/FloppyModes.h"

#include <Eigen/SPQRSupport>

#include <stdexcept>
#include <vector>

#include "linear/ContactRows.h"

namespace fj::linear {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Numerical rank of a sparse matrix, by SuiteSparseQR (its default tolerance,
// 20 (m + n) eps max_j |a_j|).
std::size_t rank_of(SparseMatrix a) {
  if (a.rows() == 0 || a.cols() == 0) return 0;
  a.makeCompressed();
  Eigen::SPQR<SparseMatrix> qr;
  qr.compute(a);
  if (qr.info() != Eigen::Success) throw std::runtime_error("SuiteSparseQR failed on C");
  return static_cast<std::size_t>(qr.rank());
}

}  // namespace

FloppyCount floppy_modes(const ContactNetwork& net) {
  FloppyCount f;
  f.dofs = net.dofs();
  if (net.kept.empty()) return f;
  const std::size_t per = net.dof_per_disk();
  // Columns: every dof of the kept disks, then the strain.
  std::vector<Eigen::Triplet<double>> entries, strain;
  std::size_t row = 0;
  const dem::ContactLaw unit{};  // the rows of C do not depend on the springs
  for (const NetworkContact& c : net.contacts) {
    const ContactRows k = contact_rows(c, unit, net.radius[c.i], net.radius[c.j], net.L);
    const bool tangential = net.frictional && !c.sliding;
    for (const Row* r : {&k.normal, &k.tangential}) {
      if (r == &k.tangential && !tangential) continue;
      for (std::size_t l = 0; l < kStrain; ++l) {
        const std::size_t d = l % 3;
        if (d == 2 && !net.frictional) continue;
        if ((*r)[l] == 0.0) continue;
        const std::uint32_t disk = l < 3 ? c.i : c.j;
        const auto col = static_cast<std::ptrdiff_t>(
            per * static_cast<std::size_t>(net.kept_of[disk]) + d);
        entries.emplace_back(static_cast<std::ptrdiff_t>(row), col, (*r)[l]);
      }
      if ((*r)[kStrain] != 0.0)
        strain.emplace_back(static_cast<std::ptrdiff_t>(row), static_cast<std::ptrdiff_t>(f.dofs),
                            (*r)[kStrain]);
      ++row;
    }
  }
  f.constraints = row;
  const auto rows = static_cast<Eigen::Index>(row);
  SparseMatrix c(rows, static_cast<Eigen::Index>(f.dofs));
  c.setFromTriplets(entries.begin(), entries.end());
  entries.insert(entries.end(), strain.begin(), strain.end());
  SparseMatrix extended(rows, static_cast<Eigen::Index>(f.dofs + 1));
  extended.setFromTriplets(entries.begin(), entries.end());
  f.rank = rank_of(c);
  f.floppy_modes = f.dofs - 2 - std::min(f.rank, f.dofs - 2);
  f.self_stresses = f.constraints - f.rank;
  f.shear_floppy = rank_of(extended) == f.rank;
  return f;
}

}  // namespace fj::linear
