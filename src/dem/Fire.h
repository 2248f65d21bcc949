#pragma once
// FIRE, the fast inertial relaxation engine (Bitzek et al., PRL 97, 170201, 2006), as FIRE 2.0
// writes it (Guenole et al., Comput. Mater. Sci. 175, 109584, 2020, Algorithm 2: semi-implicit
// Euler steps, a delay after every restart, the initial delay) with the defaults of LAMMPS'
// `min_style fire` (delaystep 20, dtgrow 1.1, dtshrink 0.5, alpha0 0.25, alphashrink 0.99,
// tmin 0.02 dt). This file is its bookkeeping: the step size and the mixing of one iteration,
// from the power P = F.v and the norms |v|, |F| of the whole system. Simulation::fire() runs the
// iterations on the engine's pair loop (docs/rest.md, "Relaxation by FIRE").
//
// Each disk is three degrees of freedom in one vector: (v_x, v_y, r w) with the forces
// (F_x, F_y, T / r), so that P = F.v + T w and the mixing treats a rolling disk like a sliding one.
//
// The forces are the law at rest (ContactLaw.h, evaluate_static): springs and Coulomb limits,
// no dashpots. One departure from FIRE 2.0: no half step back when P <= 0. The tangential springs
// integrate the relative tangential displacement of every step from the velocities that made it
// (as the dynamics does); a step back would move the disks without telling the springs.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fj::dem {

struct FireParameters {
  double dt_max = 0.25;            // tau: the largest step (LAMMPS: tmax 10 dt)
  double dt_min_factor = 0.02;     // the smallest step, in units of the integrator dt
  std::uint64_t delay = 20;        // iterations after a restart before dt may grow
  double grow = 1.1, shrink = 0.5;
  double alpha_start = 0.25, alpha_shrink = 0.99;
};

// Where a FIRE run stands between two iterations.
struct FireState {
  double dt = 0.0;       // the step of the next iteration
  double alpha = 0.0;    // the mixing of the next iteration
  std::uint64_t iterations = 0;      // since the start (the initial delay)
  std::uint64_t since_negative = 0;  // iterations since the last P <= 0 (or the start)
  double path_dt = 0.0;  // the step of the last drift, not yet added to the springs (0: none)
};

inline FireState fire_start(const FireParameters& p, double dt) {
  FireState s;
  s.dt = std::min(dt, p.dt_max);
  s.alpha = p.alpha_start;
  return s;
}

// What an iteration does to the velocities after the kick v += dt F / m: v <- keep v + push F.
// With restart, the velocities are set to zero before the kick (P <= 0: going uphill).
struct FireMix {
  double keep = 1.0, push = 0.0;
  bool restart = false;
  double dt = 0.0;  // the step of this iteration
};

// One iteration's decision from P = F.v, |v|^2 and |F|^2 (before the kick), and the state's
// update. Every thread calls it with the same sums, so every thread decides the same.
inline FireMix fire_update(FireState& s, const FireParameters& p, double dt_integrator,
                           double power, double vv, double ff) {
  FireMix m;
  ++s.iterations;
  if (power > 0.0) {
    ++s.since_negative;
    m.keep = 1.0 - s.alpha;
    m.push = ff > 0.0 ? s.alpha * std::sqrt(vv / ff) : 0.0;
    if (s.since_negative > p.delay) {
      s.dt = std::min(s.dt * p.grow, p.dt_max);
      s.alpha *= p.alpha_shrink;
    }
  } else {
    s.since_negative = 0;
    m.restart = true;
    if (s.iterations > p.delay) {  // FIRE 2.0's initial delay: no slowing down at the start
      s.alpha = p.alpha_start;
      s.dt = std::max(s.dt * p.shrink, p.dt_min_factor * dt_integrator);
    }
  }
  m.dt = s.dt;
  return m;
}

}  // namespace fj::dem
