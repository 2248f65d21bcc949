#include "dag/JobCost.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"
#include "dem/Simulation.h"
#include "pipeline/cli/CompressSettings.h"
#include "pipeline/cli/RelaxSettings.h"
#include "pipeline/cli/StageKeys.h"

namespace fj::dag {

// Calibrated in one quiet make -j2 run of the n4000 preset (2026-12-21, AMD EPYC, 2 vCPUs, from an
// empty results/, clean build of a6aefce; measure_throughput(4000) = 3.20e7, 3.32e7, 3.28e7 on
// the idle machine after it, bench_engine 3.41e7): each job's wall seconds in the event log
// against its estimate at 3.28e7. The shears (exact step counts) took 524 s against 511: the
// benchmark's rate is theirs.
//
// The solves: the seconds per saved state below are those of an older session; they are taken to
// hold at this throughput, so that the run's 8 linear jobs (93 s) are what they predict: 1.81e7
// for the engine of then, times 1.22 since the engine's pair forces are written once (issue 42:
// measure_throughput(4000) 3.25e7 -> 3.98e7, three interleaved pairs, AMD EPYC Zen 5), which
// made the engine faster and left the solves as they were.
const double kSolveReferenceThroughput = 1.81e7 * 1.22;

namespace {

// generate relaxes a random placement at phi_I = 0.75 to T < 1e-8 in a time worth
// ~kGenerateSteps (N / 500)^0.75 steps of the benchmark's engine (a dilute gas steps faster than
// a dense packing, so this is less than its true step count). The exponent is the fit of an
// earlier session's two seeds at N = 500, 1000, 2000, 4000 (0.84e6, 1.43e6, 3.2e6, 3.6e6 in its
// units); the prefactor is the calibration run's N = 4000 job (667 s; its N = 500 and 1000 jobs
// took 14 and 48 s, 18 and 59 predicted: the cooling time of one seed scatters).
constexpr double kGenerateSteps = 1.15e6;  // at N = 500
constexpr double kGenerateExponent = 0.75;
// compress (cold rule) needs about kCompressExtraSteps beyond t_relax_min per step near and
// above jamming.
constexpr double kCompressExtraSteps = 100.0;
// Under the rule of rest a compression steps at this fraction of the benchmark's rate (likely the
// rule's own test: the static forces and the rattlers every t_check = 1 tau, 20 steps, which a
// shear does not do). The two N = 4000 compressions of n4000's seed 1, 4.30e10 particle-steps
// (mu = 0.01) and 3.20e10 (mu = 1), rerun on the engine of issue 42 (pair forces written once;
// the same artifacts bitwise), one thread, quiet AMD EPYC Zen 5 at measure_throughput 3.98e7:
// 1319 s and 960 s, 0.82 and 0.84 of it. (The engine before: 1758 s and 1224 s at 3.28e7, 0.75
// and 0.80.)
constexpr double kRestStepRate = 0.83;
// Untimed relaxation of measure_throughput's placement (100 tau): its overlaps are gone and the
// list is rebuilt as rarely as in a job.
constexpr std::uint64_t kThroughputPrepSteps = 2000;

// The rule of rest (docs/rest.md, "Cost") relaxes each step as long as it takes: the tau relaxed
// per Delta phi step of a compression from phi_I = 0.75 to ~0.86-0.87, by friction, measured at
// force_tol = 1e-3, P_floor = 1e-8 (N = 1000, seed 1: 141000 tau at mu = 0.01, 238000 at mu = 1,
// over 1100 steps; most of it unjammed steps creeping down to the floor near phi_c), growing
// with N as (N / 1000)^exponent, the exponent measured at each mu from the N = 4000 compressions
// of n4000's seed 1, 0.75 -> 0.87 over 1200 steps (the last state's clock): 537026 tau at
// mu = 0.01 (447.5 a step: ln(447.5 / 128) / ln 4 = 0.90) and 399752 tau at mu = 1 (333.1 a
// step: 0.31). Both log-linear in mu between, flat beyond.
constexpr double kRestTauMu[] = {0.01, 1.0};
constexpr double kRestTauPerStep[] = {128.0, 216.0};
constexpr double kRestTauExponent[] = {0.9025, 0.3118};
// FIRE (relax.method = fire, under the rule of rest) charges its iterations as steps: its
// relax_time is iterations x dt. Measured 2026-12-25, AMD EPYC (Zen 5, AVX-512), the mean
// relax_time of the saved states from 0.77 to 0.86 (the 100-tau verification of each balanced
// one included; docs/rest.md, "What FIRE costs"): at N = 1000, three seeds, 64 tau a step at
// mu = 0.01 (49-88) and 165 at mu = 1 (118-234); at N = 4000, seed 1, 75.1 and 204.7, so the
// exponents ln(75.1 / 64) / ln 4 = 0.12 and ln(204.7 / 165) / ln 4 = 0.16. Log-linear in mu
// between, as the rule of rest's; never below t_relax_min, which FIRE iterates first. Its
// iterations test the static forces as the rule's steps do, so they are timed at kRestStepRate
// too (compress_step_rate: not measured apart).
constexpr double kFireTauPerStep[] = {64.0, 165.0};  // at N = 1000, at kRestTauMu
constexpr double kFireTauExponent[] = {0.12, 0.16};
// FIRE's generate brings a random placement at phi_I to rest in almost no work (measured the same
// day: 0.05 s at N = 1000, ~1.5e6 particle-steps at 3e7 per s): kFireGenerateSteps per disk.
constexpr double kFireGenerateSteps = 1500.0;
// The rule's saved states are at rest or unjammed below the floor, with no creeping flowing
// states: their static solves cost about half those of the cold rule's (N = 4000, seed 1,
// linear over its 607 saved states: 40 and 78 CPU s at mu = 0.01 and 1, 0.53 and 0.48 of the
// solve costs below).
constexpr double kRestSolveFactor = 0.5;
// The static solves of one saved state, one thread, at N = 4000, by friction: the mean over
// the linear jobs of that run at each mu (its two seeds, and both t_relax_min at mu = 0.01 and
// 1) of the job's wall seconds / its 607 saved states (save_fine [0.80, 0.86]: the share of
// jammed states, which cost more, grows with mu as phi_c falls, and sliding contacts make the
// least-squares QR of flowing states dearer), growing as N^1.5 (the sparse factorisations of a
// 2D contact network; measured 2000 -> 4000: x2.9 at mu = 0.01, x2.6 at mu = 1). Log-linear in
// mu between the measured mu, flat beyond them; mu = 0 on its own.
constexpr double kSolveMu[] = {1e-5, 1e-4, 1e-3, 1e-2, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0};
constexpr double kSolveSecondsPerState[] = {0.0873, 0.0672, 0.0890, 0.1244, 0.1947, 0.1562,
                                            0.1813, 0.2815, 0.4059, 0.3658, 0.2665};
constexpr double kSolveSecondsFrictionless = 0.0186;

double solve_seconds_per_state(double mu) {
  if (mu == 0.0) return kSolveSecondsFrictionless;
  constexpr std::size_t n = std::size(kSolveMu);
  if (mu <= kSolveMu[0]) return kSolveSecondsPerState[0];
  if (mu >= kSolveMu[n - 1]) return kSolveSecondsPerState[n - 1];
  std::size_t i = 0;
  while (mu > kSolveMu[i + 1]) ++i;
  const double t = std::log(mu / kSolveMu[i]) / std::log(kSolveMu[i + 1] / kSolveMu[i]);
  return kSolveSecondsPerState[i] + t * (kSolveSecondsPerState[i + 1] - kSolveSecondsPerState[i]);
}

double n_disks(const params::Params& p) { return static_cast<double>(p.integer("generate.N")); }

double steps_per_shear(const params::Params& p, double cycles) {
  return cycles * 2.0 * std::numbers::pi / (p.real("shear.omega") * p.real("integrator.dt"));
}

}  // namespace

double generate_steps(const params::Params& p) {
  if (pipeline::fire_method(p)) return n_disks(p) * kFireGenerateSteps;
  return n_disks(p) * kGenerateSteps * std::pow(n_disks(p) / 500.0, kGenerateExponent);
}

namespace {
// 0 at and below the first measured mu, 1 at and beyond the last, log-linear between.
double rest_mu_weight(double mu) {
  if (mu <= kRestTauMu[0]) return 0.0;
  if (mu >= kRestTauMu[1]) return 1.0;
  return std::log(mu / kRestTauMu[0]) / std::log(kRestTauMu[1] / kRestTauMu[0]);
}

// A quantity measured at the two mu of kRestTauMu, at mu.
double at_mu(const double (&measured)[2], double mu) {
  const double t = rest_mu_weight(mu);
  return measured[0] + t * (measured[1] - measured[0]);
}

// The tau relaxed per step at N disks, from the tau at N = 1000 and the exponent in N measured.
double tau_per_step(const double (&tau)[2], const double (&exponent)[2], double mu, double disks) {
  return at_mu(tau, mu) * std::pow(disks / 1000.0, at_mu(exponent, mu));
}
}  // namespace

double compress_steps(const params::Params& p, double mu) {
  const double steps = std::round((p.real("compress.phi_max") - p.real("generate.phi_I")) /
                                  p.real("compress.delta_phi"));
  if (pipeline::fire_method(p)) {  // at least t_relax_min / dt iterations a step (min_time)
    const double tau = std::max(tau_per_step(kFireTauPerStep, kFireTauExponent, mu, n_disks(p)),
                                p.real("relax.t_relax_min"));
    return n_disks(p) * steps * tau / p.real("integrator.dt");
  }
  if (p.text("relax.rule") == "rest")
    return n_disks(p) * steps * tau_per_step(kRestTauPerStep, kRestTauExponent, mu, n_disks(p)) /
           p.real("integrator.dt");
  return n_disks(p) * steps *
         (p.real("relax.t_relax_min") / p.real("integrator.dt") + kCompressExtraSteps);
}

double shear_steps(const params::Params& p) {
  return n_disks(p) * steps_per_shear(p, static_cast<double>(p.integer("shear.cycles")));
}

double find_phic_steps(const params::Params& p) {
  const double grid =
      static_cast<double>(pipeline::save_grid(p.real("generate.phi_I"), p).size());
  return 1.5 * std::ceil(std::sqrt(grid)) * shear_steps(p);  // 8-17 trials measured at 171
}

double linear_seconds(const params::Params& p, double mu) {
  const double states =
      static_cast<double>(pipeline::save_grid(p.real("generate.phi_I"), p).size());
  const double rule = p.text("relax.rule") == "rest" ? kRestSolveFactor : 1.0;
  return rule * states * solve_seconds_per_state(mu) * std::pow(n_disks(p) / 4000.0, 1.5);
}

double solve_seconds_at(double reference_seconds, double particle_steps_per_second) {
  return reference_seconds * kSolveReferenceThroughput / particle_steps_per_second;
}

double compress_step_rate(const params::Params& p) {
  return p.text("relax.rule") == "rest" ? kRestStepRate : 1.0;
}

double job_seconds(const Job& job, double particle_steps_per_second) {
  return job.particle_steps / (particle_steps_per_second * job.step_rate) +
         solve_seconds_at(job.solve_seconds, particle_steps_per_second);
}

double measure_throughput(std::size_t n) {
  using namespace dem;
  n = std::max<std::size_t>(64, std::min<std::size_t>(n, 4000)) & ~std::size_t{1};
  // The stages step packings near rest, whose neighbour list is rebuilt rarely; a placement
  // timed at once (as before 2026-12-21) still flies apart, rebuilds the list every few steps
  // and read this host's rate 20-50% below the jobs'. So relax it first, untimed, then time
  // a slow frictional shear of it (bench_engine's system, shorter).
  Simulation prep(random_placement(n, 0.86, 1), ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  prep.run(kThroughputPrepSteps, 0);
  SystemState packed = prep.state();
  packed.time_origin = 0.0;
  packed.step = 0;
  ContactLaw law;
  law.mu = 0.1;
  Simulation sim(packed, law, ShearProtocol{1e-4, 1e-3}, {0.05, 0.3, 1});
  sim.run(100, 0);  // first touch of every buffer
  const std::uint64_t steps = std::max<std::uint64_t>(400, 8000000 / n);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps, 100);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(n) * static_cast<double>(steps) / s;
}

}  // namespace fj::dag
