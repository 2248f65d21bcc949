#pragma once
// One job of a plan (Plan.h): the stage run that makes one artifact, named by its key, with its
// arguments, its inputs and its estimated work (JobCost.h).

#include <string>
#include <vector>

namespace fj::dag {

struct Job {
  std::string stage, key;
  std::vector<std::string> args;    // the stage's own options (validated numbers, keys, names)
  std::vector<std::string> sets;    // extra --set overrides (key=number)
  std::vector<std::string> inputs;  // keys of the jobs it reads
  std::string label;                // for people: "shear mu=0.01 seed=1 phi=0.87 gamma0=1e-06"
  double particle_steps = 0.0;      // estimated work (JobCost.h)
  std::string params_yaml;          // the params in its key, for explanations
  double solve_seconds = 0.0;       // estimated work that is not engine steps: static solves
  double step_rate = 1.0;           // its particle-steps per second over measure_throughput's
};

}  // namespace fj::dag
