#pragma once
// How long a preset takes on a number of cores, so that a user can size an allocation: the DAG's
// critical path (the longest chain of jobs, each waiting for its inputs) and the work per core,
// every job's duration taken from job_seconds (Cost.h), one job per core. This bounds a
// schedule and makes none: make -jN picks the order, Slurm the place (docs/dag.md).

#include <cstddef>
#include <string>
#include <vector>

namespace fj::dag {

struct Plan;

struct CriticalPath {
  double work_seconds = 0.0;       // every job's seconds, summed: the CPU time
  double path_seconds = 0.0;       // the longest chain's
  std::vector<std::size_t> chain;  // its jobs, indices into plan.jobs, inputs first
};

// `only_stale`: a job whose artifact is in the store takes no time (what is still to run).
CriticalPath critical_path(const Plan& plan, double particle_steps_per_second,
                           bool only_stale = false);

// No schedule on `cores` cores is shorter than the chain, nor than the work per core.
double wall_lower_bound(const CriticalPath& path, std::size_t cores);
// A schedule that never leaves a core idle while a job is ready, as make -j`cores` does, is no
// longer than work / cores + (1 - 1 / cores) chain (Graham's bound for list scheduling).
double greedy_upper_bound(const CriticalPath& path, std::size_t cores);

// What `make cost CORES=n` prints below the cost table: the wall clock on `cores` cores and the
// longest chain, job by job; and the same for what is still to run when part of it is done.
std::string wall_clock_report(const Plan& plan, double particle_steps_per_second,
                              std::size_t cores);

}  // namespace fj::dag
