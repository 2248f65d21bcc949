#include "linear/StiffnessMatrix.h"

#include <vector>

#include "linear/ContactRows.h"

namespace fj::linear {

namespace {

// The local variable l of a contact as an unknown (-1: pinned, or a rotation without friction).
std::ptrdiff_t unknown_of_local(const ContactNetwork& net, const NetworkContact& c, std::size_t l) {
  const std::size_t d = l % 3;
  if (d == 2 && !net.frictional) return -1;
  const std::uint32_t disk = l < 3 ? c.i : c.j;
  return unknown_of(net, static_cast<std::size_t>(net.kept_of[disk]), d);
}

}  // namespace

StiffnessSystem stiffness_system(const ContactNetwork& net, const dem::ContactLaw& law) {
  StiffnessSystem sys;
  if (net.kept.size() < 2) return sys;
  const std::size_t n = net.dofs() - 2;
  sys.b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  sys.stress = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(net.contacts.size() * 36);
  for (const NetworkContact& c : net.contacts) {
    const ContactRows k = contact_rows(c, law, net.radius[c.i], net.radius[c.j], net.L);
    // The six outputs: forces and torques on i, then on j.
    const Row* rows[6] = {&k.fx, &k.fy, &k.ft, &k.fx, &k.fy, &k.ft};
    const double scale[6] = {1.0, 1.0, -net.radius[c.i], -1.0, -1.0, -net.radius[c.j]};
    std::ptrdiff_t unknown[kLocal - 1];
    for (std::size_t l = 0; l + 1 < kLocal; ++l) unknown[l] = unknown_of_local(net, c, l);
    for (std::size_t out = 0; out < 6; ++out) {
      const std::ptrdiff_t row = unknown[out];
      if (row < 0) continue;
      for (std::size_t l = 0; l + 1 < kLocal; ++l)
        if (unknown[l] >= 0 && (*rows[out])[l] != 0.0)
          entries.emplace_back(row, unknown[l], -scale[out] * (*rows[out])[l]);  // K = -dF/dq
      sys.b[row] += scale[out] * (*rows[out])[kStrain];
    }
    for (std::size_t l = 0; l + 1 < kLocal; ++l)
      if (unknown[l] >= 0) sys.stress[unknown[l]] += k.stress[l];
    sys.affine_modulus += k.stress[kStrain];
  }
  sys.K.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  sys.K.setFromTriplets(entries.begin(), entries.end());  // duplicates summed in entry order
  sys.K.makeCompressed();
  return sys;
}

}  // namespace fj::linear
