#pragma once
// What a preset costs before it runs: its jobs' costs (JobCost.h) per stage, and the table of
// CPU hours `make cost` prints.

#include <cstddef>
#include <string>
#include <vector>

#include "dag/JobCost.h"
#include "params/Params.h"

namespace fj::dag {

struct Plan;

struct StageCost {
  std::string stage;
  std::size_t runs = 0, stale = 0;
  double particle_steps = 0.0, stale_particle_steps = 0.0;
  double solve_seconds = 0.0, stale_solve_seconds = 0.0;  // not engine steps (linear)
};

// Per stage, in pipeline order; `stale` counts jobs whose artifact is not in the store.
std::vector<StageCost> cost_by_stage(const Plan& plan);

// The cost table as text, with CPU hours at `throughput` particle-steps/s per process.
std::string cost_report(const Plan& plan, double throughput, bool measured);

// What one G point (one shear of shear.cycles cycles) costs at the paper's omega = 1e-4 at
// N = 4000 and N = 1000, beside one at the preset's own omega and N, at `throughput`: the presets
// shear at a larger omega until the study decides where the paper's is needed (issue 42).
std::string paper_omega_report(const params::Params& preset, double throughput);

}  // namespace fj::dag
