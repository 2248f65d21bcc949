#pragma once
// The relaxation of SPEC §4 (the cold rule, and the rule of rest of Rest.h) and one affine
// compression step: the engine-level steps that src/protocol/ builds its protocols from.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>

#include "dem/Rest.h"
#include "dem/Simulation.h"
#include "dem/SystemState.h"

namespace fj::dem {

struct RelaxSettings {
  double temperature_threshold = 1e-8;  // T_th, in k_n d0^2
  double min_time = 0.0;                // t_relax_min: relax at least this long (SPEC §4)
  // The rule of rest (Rest.h, docs/rest.md): when set, cold is not enough; the relaxation goes on
  // until the state is balanced (static force ratio <= force_tolerance) or unjammed (P below
  // pressure_floor), tested every check_interval once T < T_th.
  bool mechanical_rest = false;
  double force_tolerance = 1e-3;
  double pressure_floor = 1e-8;
  double check_interval = 1.0;  // tau
  std::uint64_t max_steps = 100'000'000;
  std::uint64_t report_every = 0;       // steps between progress calls; 0: never
  std::function<void(std::uint64_t step, double temperature)> progress;
};

struct RelaxResult {
  std::uint64_t steps;
  double temperature;
  RestMeasure rest;     // of the final state (measured under either rule)
  RestClass rest_class;  // of the final state, under criteria()
};

inline RestCriteria criteria(const RelaxSettings& s) {
  return {s.temperature_threshold, s.force_tolerance, s.pressure_floor};
}

class RelaxationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs the damped dynamics for at least min_time, then until T < T_th (and, with
// mechanical_rest, until at_rest()). Throws RelaxationError, naming the temperature (and the
// force ratio) reached, when max_steps pass first.
RelaxResult relax(Simulation& sim, const RelaxSettings& settings);

// One affine compression step to packing fraction phi_new: L and every position about the centre
// are scaled by sqrt(phi / phi_new); momenta, spins and contact history are kept.
void compress_to(Simulation& sim, double phi_new);

double packing_fraction(const Simulation& sim);

}  // namespace fj::dem
