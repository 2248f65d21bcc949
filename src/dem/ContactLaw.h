#pragma once
// The Cundall-Strack contact law of SPEC §2 (supplement Eqs. S1-S12, restoring sign fixed).
// Read this file beside SPEC §2: one function, evaluate(), is the whole law.
//
// Geometry of a pair (i, j): n = (r_i - r_j)/|r_i - r_j| points from j to i, t = (-n_y, n_x).
// The force on i is F_n n + F_t t, the force on j is the opposite, and both disks feel the
// torque -(d/2) F_t (same sign on both). Velocities are lab-frame:
//   v_n = u.n,  v_t = u.t - (d_i w_i + d_j w_j)/2,  u = v_i - v_j + gammadot r_ij,y x_hat.

#include <cmath>

namespace fj::dem {

// What a slipping contact does with its tangential spring delta.
enum class TangentialRule {
  kFrozen,   // the paper: delta integrates v_t only while stuck and is left as it is in slip
  kRescale,  // LAMMPS and most DEM codes: in slip delta is set so the spring sits at the limit
};

// Parameters of the law: immutable during a run, part of every artifact's key.
struct ContactLaw {
  double kn = 1.0;     // normal spring
  double kt = 1.0;     // tangential spring
  double eta_n = 1.0;  // normal dashpot (constant, not reduced-mass)
  double eta_t = 1.0;  // tangential dashpot
  double mu = 0.0;     // Coulomb friction coefficient; 0 = frictionless, no rotation
  TangentialRule rule = TangentialRule::kFrozen;

  bool frictional() const { return mu > 0.0; }
};

struct ContactForce {
  double fn;     // normal force along n (positive = repulsive), includes the dashpot
  double ft;     // tangential force along t
  bool sliding;  // Coulomb limit reached this step
};

// One contact, overlap xi > 0, over one step dt. The order is: test with the old delta, set
// the force, then update delta:
//   Ft~ = -(kt delta + eta_t v_t)                                 (restoring spring)
//   stick if |Ft~| < mu kn xi:  F_t = Ft~,            delta += v_t dt
//   slip otherwise:             F_t = mu kn xi sign(Ft~),
//                               delta unchanged (kFrozen) or delta = -(F_t + eta_t v_t)/kt (kRescale)
// Coulomb bounds F_t by the elastic normal force kn xi only, not by the dashpot.
inline ContactForce evaluate(const ContactLaw& law, double xi, double vn, double vt, double& delta,
                             double dt) {
  // Straight-line code with selects, no branches: stick and slip alternate unpredictably near
  // the Coulomb limit, and the pair loop is vectorised through this function.
  const bool friction = law.frictional();
  const double trial = -(law.kt * delta + law.eta_t * vt);
  const double limit = law.mu * law.kn * xi;
  const bool stick = std::fabs(trial) < limit;
  const double slip_force = std::copysign(limit, trial);
  const double slip_delta =
      law.rule == TangentialRule::kRescale ? -(slip_force + law.eta_t * vt) / law.kt : delta;
  ContactForce f;
  f.fn = law.kn * xi - law.eta_n * vn;
  f.ft = friction ? (stick ? trial : slip_force) : 0.0;  // mu = 0: no tangential force at all
  f.sliding = friction && !stick;
  delta = friction ? (stick ? delta + vt * dt : slip_delta) : delta;
  return f;
}

// The same law at rest, for a minimiser (Fire.h): no dashpots, and the stick test made with the
// spring the step would leave, delta + slide (slide = v_t dt, this step's relative tangential
// displacement), not with the old one:
//   stick if |kt (delta + slide)| < mu kn xi:  F_t = -kt (delta + slide),  delta += slide
//   slip otherwise:  F_t = mu kn xi sign(-(delta + slide)),
//                    delta unchanged (kFrozen) or delta = -F_t / kt (kRescale)
// As v -> 0 this is evaluate()'s test (both stick while kt |delta| < mu kn xi): the quasi-static
// limit of the dynamics' rule. Without a dashpot in the trial force, the old-delta test would let
// a spring left past the limit (its contact's overlap fell) push its contact backwards with the
// full Coulomb force for ever; here a slip always opposes the slide, and a step back re-sticks.
inline ContactForce evaluate_static(const ContactLaw& law, double xi, double slide, double& delta) {
  const bool friction = law.frictional();
  const double moved = delta + slide;
  const double trial = -law.kt * moved;
  const double limit = law.mu * law.kn * xi;
  const bool stick = std::fabs(trial) < limit;
  const double slip_force = std::copysign(limit, trial);
  const double slip_delta = law.rule == TangentialRule::kRescale ? -slip_force / law.kt : delta;
  ContactForce f;
  f.fn = law.kn * xi;
  f.ft = friction ? (stick ? trial : slip_force) : 0.0;
  f.sliding = friction && !stick;
  delta = friction ? (stick ? moved : slip_delta) : delta;
  return f;
}

}  // namespace fj::dem
