#pragma once
// The relaxation of SPEC §4 (the cold rule, and the rule of rest of Rest.h) by one of two methods,
// and one affine compression step: the engine-level steps that src/protocol/ builds its
// protocols from.
//
// The method is what moves the disks between two tests (docs/rest.md):
// - kDynamics: the damped dynamics of the law itself (SPEC §3 without shear), today's method;
// - kFire: FIRE on the static law (Fire.h, Simulation::fire): the springs and the Coulomb limit
//   without the dashpots, the springs carried along the path as the dynamics carries them. It
//   ends a step without integrating its creep; its velocities are not physical, so the state it
//   leaves is halted (every momentum and spin zero). It needs the rule of rest (mechanical_rest):
//   the test of Rest.h is what it stops on, so a saved state's class means the same under both.
// Under kFire a "step" of min_time, check_interval and max_steps is one FIRE iteration, and the
// clock advances by dt per iteration: relax_time is then work in steps of the dynamics, not time.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>

#include "dem/Fire.h"
#include "dem/Rest.h"
#include "dem/Simulation.h"
#include "dem/SystemState.h"

namespace fj::dem {

enum class RelaxMethod { kDynamics, kFire };

const char* to_string(RelaxMethod m);  // "dynamics", "fire": the values of relax.method

struct RelaxSettings {
  RelaxMethod method = RelaxMethod::kDynamics;
  FireParameters fire;    // kFire
  // T_th (cold: T < T_th), and the rule of rest's force_tolerance and pressure_floor (Rest.h).
  RestCriteria criteria;
  double min_time = 0.0;  // t_relax_min: relax at least this long (SPEC §4)
  // The rule of rest (Rest.h, docs/rest.md): when set, cold is not enough; the relaxation goes on
  // until the state is balanced (static force ratio <= criteria.force_tolerance) or unjammed (P
  // below criteria.pressure_floor), tested every check_interval once T < T_th.
  bool mechanical_rest = false;
  double check_interval = 1.0;  // tau
  std::uint64_t max_steps = 100'000'000;
  std::uint64_t report_every = 0;       // steps between progress calls; 0: never
  // The temperature (kDynamics), or the static force ratio (kFire: its velocities are FIRE's).
  std::function<void(std::uint64_t step, double measure)> progress;
};

struct RelaxResult {
  std::uint64_t steps;
  double temperature;
  RestMeasure rest;     // of the final state (measured under either rule)
  RestClass rest_class;  // of the final state, under the settings' criteria
};


class RelaxationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Relaxes by settings.method for at least min_time, then until T < T_th (and, with
// mechanical_rest, until at_rest()). Throws RelaxationError, naming phi, the temperature (and the
// force ratio and P) reached, when max_steps pass first; std::invalid_argument for kFire without
// mechanical_rest.
RelaxResult relax(Simulation& sim, const RelaxSettings& settings);

// Relaxes exactly `time` (tau; under kFire, time / dt iterations) by settings.method, whatever
// the state reaches on the way: check_rest's window (protocol/RestCheck.h).
void relax_for(Simulation& sim, const RelaxSettings& settings, double time);

// One affine compression step to packing fraction phi_new: L and every position about the centre
// are scaled by sqrt(phi / phi_new); momenta, spins and contact history are kept.
void compress_to(Simulation& sim, double phi_new);

double packing_fraction(const Simulation& sim);

}  // namespace fj::dem
