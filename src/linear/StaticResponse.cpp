#include "linear/StaticResponse.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SPQRSupport>
#include <Eigen/SparseLU>

#include <cmath>
#include <limits>

#include "linear/StiffnessMatrix.h"

namespace fj::linear {

std::string to_string(ResponseStatus status) {
  switch (status) {
    case ResponseStatus::kRigid:
      return "rigid";
    case ResponseStatus::kUnjammed:
      return "unjammed";
    case ResponseStatus::kFlowing:
      return "flowing";
    case ResponseStatus::kFailed:
      return "failed";
  }
  return "?";
}

ShearResponse shear_response(const ContactNetwork& net, const dem::ContactLaw& law,
                             const StaticOptions& options) {
  ShearResponse out;
  out.floppy = floppy_modes(net);
  const StiffnessSystem sys = stiffness_system(net, law);
  out.g_affine = sys.affine_modulus;
  if (net.kept.size() < 2 || out.floppy.shear_floppy) {
    out.status = ResponseStatus::kUnjammed;
    out.g_nonaffine = -out.g_affine;
    out.g = 0.0;
    return out;
  }
  const double norm_b = sys.b.norm();
  const auto residual_of = [&](const Eigen::VectorXd& q) {
    return norm_b > 0.0 ? (sys.K * q - sys.b).norm() / norm_b : (sys.K * q).norm();
  };
  const auto accept = [&](const Eigen::VectorXd& q, Solver solver) {
    out.solver = solver;
    out.residual = residual_of(q);
    out.g_nonaffine = sys.stress.dot(q);
    out.g = out.g_affine + out.g_nonaffine;
    return out.residual <= options.max_residual && std::isfinite(out.g);
  };
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(sys.K);
  if (lu.info() == Eigen::Success && accept(lu.solve(sys.b), Solver::kLU)) {
    out.status = ResponseStatus::kRigid;
    return out;
  }
  out.message = lu.info() == Eigen::Success
                    ? "sparse LU: relative residual " + std::to_string(out.residual)
                    : "sparse LU failed: " + lu.lastErrorMessage();
  // Floppy modes make K singular. Those the strain does not drive (gears that counter-rotate)
  // leave b in the range of K, and the least-squares solution of a rank-revealing QR is exact.
  // Those it drives have no static answer: under the frozen-slip rule the sliding contacts of a
  // few disks slip on as the strain grows, and only the least-squares part of the response is
  // stored elastically (kFlowing, with its residual).
  if (out.floppy.floppy_modes > 0) {
    Eigen::SPQR<Eigen::SparseMatrix<double>> qr;
    qr.compute(sys.K);
    if (qr.info() == Eigen::Success) {
      const bool exact = accept(qr.solve(sys.b), Solver::kQR);
      if (std::isfinite(out.g)) {
        out.status = exact ? ResponseStatus::kRigid : ResponseStatus::kFlowing;
        out.message = exact ? "" : "the strain drives " + std::to_string(out.floppy.floppy_modes) +
                                       " floppy mode(s): least-squares residual " +
                                       std::to_string(out.residual);
        return out;
      }
    }
    out.message += "; least-squares QR failed";
  }
  out.status = ResponseStatus::kFailed;
  out.message += " (tolerance " + std::to_string(options.max_residual) + ")";
  out.g = out.g_nonaffine = std::numeric_limits<double>::quiet_NaN();
  return out;
}

StaticResult static_response(const dem::SystemState& state, const dem::ContactLaw& law,
                             const StaticOptions& options) {
  const ContactNetwork net = contact_network(state, law, SlidingContacts::kSliding);
  StaticResult r;
  r.disks = net.disks;
  r.rattlers = net.rattlers();
  r.contacts = net.contacts.size();
  r.sliding = net.sliding;
  r.stuck = r.contacts - r.sliding;
  r.response = shear_response(net, law, options);
  r.all_stuck = net.sliding == 0
                    ? r.response
                    : shear_response(contact_network(state, law, SlidingContacts::kAllStuck), law,
                                     options);
  return r;
}

}  // namespace fj::linear
