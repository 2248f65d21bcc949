#pragma once
// What a preset costs before it runs: its jobs' costs (JobCost.h) per stage, and the table of
// CPU hours `make cost` prints.

#include <cstddef>
#include <string>
#include <vector>

#include "dag/JobCost.h"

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

}  // namespace fj::dag
