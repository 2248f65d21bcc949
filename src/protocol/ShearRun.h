#pragma once
// The shear protocol (SPEC §4): from a saved state, gamma(t) = gamma0 (1 - cos omega t) for
// n_cycles periods, recording the shear stress, pressure and sliding fraction at a fixed
// sampling interval, and the coordination number at the end of every cycle.

#include <cstdint>
#include <functional>
#include <vector>

#include "dem/Simulation.h"

namespace fj::protocol {

struct ShearSpec {
  dem::ContactLaw law;
  double gamma0 = 1e-6;
  double omega = 1e-4;
  int cycles = 2;
  std::uint64_t sample_every = 10;  // MD steps between stress samples
  dem::IntegratorSettings integrator;
};

struct ShearRecord {
  // One row per sample.
  std::vector<double> time, strain, shear_stress, pressure, sliding_fraction;
  // One row per completed cycle: coordination with rattlers removed and raw.
  std::vector<double> cycle_end_time, z, z_raw;
  std::uint64_t steps_per_cycle = 0;  // the period 2 pi / omega, rounded to whole steps
  dem::SystemState final_state;
};

// The clock and the strain start at zero. The run lasts cycles * steps_per_cycle steps, with
// steps_per_cycle = round(2 pi / (omega dt)), plus 3 sample intervals and a step, so that the
// samples cover the last cycle with room for end corrections; samples are taken at steps that
// are multiples of sample_every, the first at step 0 (before any shear).
ShearRecord shear(const dem::SystemState& start, const ShearSpec& spec,
                  const std::function<void(std::uint64_t step, std::uint64_t total)>& progress = {});

}  // namespace fj::protocol
