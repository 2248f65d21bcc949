#include "linear/StaticResponse.h"

#include <cmath>
#include <limits>

#include "linear/LinearSolve.h"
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
                             const StaticOptions& options, const FloppyCount* known) {
  ShearResponse out;
  out.floppy = known ? *known : floppy_modes(net);
  const StiffnessSystem sys = stiffness_system(net, law);
  out.g_affine = sys.affine_modulus;
  if (net.kept.size() < 2 || out.floppy.shear_floppy) {
    out.status = ResponseStatus::kUnjammed;
    out.g_nonaffine = -out.g_affine;
    out.g = 0.0;
    return out;
  }
  // Floppy modes make K singular. Those the strain does not drive (gears that counter-rotate)
  // leave b in the range of K, and least squares is exact. Those it drives have no static answer:
  // under the frozen-slip rule the sliding contacts of a few disks slip on as the strain grows,
  // and only the least-squares part of the response is stored elastically (kFlowing).
  const bool floppy = out.floppy.floppy_modes > 0;
  const Solution s = solve_stiffness(sys.K, sys.b, floppy, options.max_residual);
  out.solver = s.solver;
  out.residual = s.residual;
  out.g_nonaffine = sys.stress.dot(s.q);
  out.g = out.g_affine + out.g_nonaffine;
  if (s.exact) {
    out.status = ResponseStatus::kRigid;
  } else if (floppy && s.solver == Solver::kQR && std::isfinite(out.g)) {
    out.status = ResponseStatus::kFlowing;
    out.message = "the strain drives floppy modes (" + std::to_string(out.floppy.floppy_modes) +
                  "): least-squares residual " + std::to_string(s.residual);
  } else {
    out.status = ResponseStatus::kFailed;
    out.message = s.message + " (tolerance " + std::to_string(options.max_residual) + ")";
    out.g = out.g_nonaffine = std::numeric_limits<double>::quiet_NaN();
  }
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
  r.restuck = net.restuck;
  r.response = shear_response(net, law, options);
  if (net.sliding == net.restuck) {  // every contact responds as stuck already
    r.all_stuck = r.response;
    return r;
  }
  // Sticking the sliding contacts adds one constraint each. When the sliding network is rigid
  // (no floppy mode, shear not floppy), so is the stuck one, with that many more self-stresses.
  const ContactNetwork stuck = contact_network(state, law, SlidingContacts::kAllStuck);
  const FloppyCount& f = r.response.floppy;
  if (f.floppy_modes == 0 && !f.shear_floppy) {
    FloppyCount more = f;
    more.constraints += net.sliding - net.restuck;
    more.self_stresses += net.sliding - net.restuck;
    r.all_stuck = shear_response(stuck, law, options, &more);
  } else {
    r.all_stuck = shear_response(stuck, law, options);
  }
  return r;
}

}  // namespace fj::linear
