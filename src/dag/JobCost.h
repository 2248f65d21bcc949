#pragma once
// What one job costs before it runs: particle-steps from the protocol's own numbers, seconds of
// static solves, and the seconds at a throughput (this build's, measured on the spot by a short
// run of the engine, or given). Plan.cpp fills each Job with them; Cost.h sums them per stage.
//
// Exact for shears (cycles x 2 pi / (omega dt) steps). Estimates elsewhere, stated as such:
// - generate: relaxing a random placement is a cooling gas; worth ~1.15e6 (N / 500)^0.75 steps
//   of the benchmark (calibrated on one n4000 run; SPEC §4 says ~1e6 steps at N = 1000); by FIRE
//   nearly free (worth 1500 steps; 0.05 s measured at N = 1000).
// - compress: every Delta phi step relaxes for t_relax_min and then until T < T_th; the second
//   part is taken as kCompressExtraSteps per step. Under the rule of rest, the tau measured per
//   step; by FIRE, its iterations as steps (measured per step too).
// - find_phic: a coarse-then-fine scan shears ~1.5 sqrt(grid size) states.
// - linear: seconds per saved state by mu, measured at N = 4000 and scaled as N^1.5.

#include <cstddef>

#include "dag/Job.h"
#include "params/Params.h"

namespace fj::dag {

double generate_steps(const params::Params& p);
// Particle-steps of one compression at friction mu: t_relax_min (+ a measured extra) per step
// under the cold rule; the tau the rule of rest was measured to relax per step (docs/rest.md);
// under relax.method = fire the iterations measured per step (iterations x dt is its relax_time).
double compress_steps(const params::Params& p, double mu);
// How fast a compression steps against measure_throughput's system (Job::step_rate): under the
// rule of rest the static forces are measured every relax.t_check tau, a cost the shear's steps
// do not carry (measured); 1 under the cold rule (not measured).
double compress_step_rate(const params::Params& p);
double shear_steps(const params::Params& p);
double find_phic_steps(const params::Params& p);
// CPU seconds of the static solves of one compression's saved states at friction mu, on the
// machine they were timed on: a cost per saved state at that mu (measured at N = 4000 on
// n4000's save grid, log-linear in mu between the measured ones), scaled as N^1.5.
double linear_seconds(const params::Params& p, double mu);

// The engine's throughput (measure_throughput(4000), particle-steps/s) at which the tabulated
// solve seconds hold (calibrated on one n4000 run, JobCost.cpp). On another machine the solves
// are taken to scale as the engine does (both one thread, CPU-bound): `reference_seconds` there
// take reference_seconds * kSolveReferenceThroughput / particle_steps_per_second.
extern const double kSolveReferenceThroughput;
double solve_seconds_at(double reference_seconds, double particle_steps_per_second);

// The estimated seconds one job takes on one process running `particle_steps_per_second`: its
// particle-steps at that rate times its step_rate, plus its other work (the static solves of a
// linear job, scaled by solve_seconds_at). The one place a job's duration is computed (the CPU
// hours of Cost.h, the critical path in CriticalPath.h, plan's "still to run").
double job_seconds(const Job& job, double particle_steps_per_second);

// Particle-steps per second of one thread of this build on `n` disks near jamming, as the stages
// step them: a relaxed packing under slow frictional shear (~1-2 s at N = 4000).
double measure_throughput(std::size_t n);

}  // namespace fj::dag
