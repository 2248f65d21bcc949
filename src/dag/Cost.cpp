#include "dag/Cost.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "dag/Plan.h"
#include "dem/Protocols.h"
#include "dem/Simulation.h"
#include "pipeline/StageKeys.h"

namespace fj::dag {

namespace {

// Measured on this project's presets: generate relaxes a random placement at phi_I = 0.75 to
// T < 1e-8 in ~1e6 steps at N = 500 and ~5.3e6 at N = 4000 (so ~1e6 (N / 500)^0.8); compress
// needs about kCompressExtraSteps beyond t_relax_min per step near and above jamming.
constexpr double kGenerateSteps = 1.0e6;  // at N = 500
constexpr double kCompressExtraSteps = 100.0;
// The static solves of one state, one thread, at N = 4000, growing as N^1.5 (the sparse
// factorisations of a 2D contact network): kUnjammedSeconds below phi_c, kJammedSeconds at or
// above it (rigid or flowing: the factorisations and the least-squares QR). Fitted to the CPU
// time of two whole n4000 compressions in one run (`/usr/bin/time linear --threads 1`, 608
// states each): mu = 0.01 99.3 s (263 states above phi_c), mu = 1 147.0 s (523 above).
constexpr double kUnjammedSeconds = 0.084;
constexpr double kJammedSeconds = 0.267;
}  // namespace

// The engine's throughput in that session (`make cost` at its start, quiet, AMD EPYC 2 vCPUs).
const double kSolveReferenceThroughput = 2.24e7;

namespace {
// Where the jammed states start: phi_c(mu) of the n4000 preset (N = 4000, t_relax_min = 20),
// log-linear between mu = 0.01, 0.1 and 1, flat outside. Higher mu jams lower, so a compression
// has more jammed states and costs more (mu = 1: 1.5x mu = 0.01).
double phi_c_estimate(double mu) {
  constexpr double kMu[] = {0.01, 0.1, 1.0}, kPhi[] = {0.834, 0.825, 0.808};
  if (!(mu > kMu[0])) return kPhi[0];
  if (mu >= kMu[2]) return kPhi[2];
  const int i = mu < kMu[1] ? 0 : 1;
  const double t = std::log(mu / kMu[i]) / std::log(kMu[i + 1] / kMu[i]);
  return kPhi[i] + t * (kPhi[i + 1] - kPhi[i]);
}

double n_disks(const params::Params& p) { return static_cast<double>(p.integer("generate.N")); }

double steps_per_shear(const params::Params& p, double cycles) {
  return cycles * 2.0 * std::numbers::pi / (p.real("shear.omega") * p.real("integrator.dt"));
}

}  // namespace

double generate_steps(const params::Params& p) {
  return n_disks(p) * kGenerateSteps * std::pow(n_disks(p) / 500.0, 0.8);
}

double compress_steps(const params::Params& p) {
  const double steps = std::round((p.real("compress.phi_max") - p.real("generate.phi_I")) /
                                  p.real("compress.delta_phi"));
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
  double seconds = 0.0;
  const double phi_c = phi_c_estimate(mu);
  for (double phi : pipeline::save_grid(p.real("generate.phi_I"), p))
    seconds += phi >= phi_c ? kJammedSeconds : kUnjammedSeconds;
  return seconds * std::pow(n_disks(p) / 4000.0, 1.5);
}

std::vector<StageCost> cost_by_stage(const Plan& plan) {
  std::vector<StageCost> out;
  for (const char* stage :
       {"generate", "compress", "linear", "find_phic", "shear", "fit_scaling", "fit_g0_dz"})
    out.push_back({stage});
  for (const Job& j : plan.jobs)
    for (StageCost& c : out)
      if (c.stage == j.stage) {
        ++c.runs;
        c.particle_steps += j.particle_steps;
        c.solve_seconds += j.solve_seconds;
        if (!std::filesystem::exists(plan.artifact(j))) {
          ++c.stale;
          c.stale_particle_steps += j.particle_steps;
          c.stale_solve_seconds += j.solve_seconds;
        }
      }
  return out;
}

double solve_seconds_at(double reference_seconds, double particle_steps_per_second) {
  return reference_seconds * kSolveReferenceThroughput / particle_steps_per_second;
}

double job_seconds(const Job& job, double particle_steps_per_second) {
  return job.particle_steps / particle_steps_per_second +
         solve_seconds_at(job.solve_seconds, particle_steps_per_second);
}

double measure_throughput(std::size_t n) {
  using namespace dem;
  n = std::max<std::size_t>(64, std::min<std::size_t>(n, 4000)) & ~std::size_t{1};
  ContactLaw law;
  law.mu = 0.1;
  Simulation sim(random_placement(n, 0.86, 1), law, ShearProtocol{1e-4, 1e-3}, {0.05, 0.3, 1});
  sim.run(200, 0);  // first touch, the first list
  const std::uint64_t steps = std::max<std::uint64_t>(200, 4000000 / n);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps, 100);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(n) * static_cast<double>(steps) / s;
}

std::string cost_report(const Plan& plan, double throughput, bool measured) {
  std::ostringstream o;
  char line[200];
  o << "cost of preset " << plan.preset << " (" << plan.paths.params.string() << "):\n";
  std::snprintf(line, sizeof line, "  %-12s %6s %6s %14s %14s %10s\n", "stage", "runs", "stale",
                "particle-steps", "stale p-steps", "CPU hours");
  o << line;
  double total = 0.0, solves = 0.0, seconds = 0.0, stale_seconds = 0.0;
  for (const Job& j : plan.jobs) {
    seconds += job_seconds(j, throughput);
    if (!std::filesystem::exists(plan.artifact(j))) stale_seconds += job_seconds(j, throughput);
  }
  for (const StageCost& c : cost_by_stage(plan)) {
    const double hours =
        (c.particle_steps / throughput + solve_seconds_at(c.solve_seconds, throughput)) / 3600.0;
    std::snprintf(line, sizeof line, "  %-12s %6zu %6zu %14.3e %14.3e %10.3g\n", c.stage.c_str(),
                  c.runs, c.stale, c.particle_steps, c.stale_particle_steps, hours);
    o << line;
    total += c.particle_steps;
    solves += c.solve_seconds;
  }
  std::snprintf(line, sizeof line,
                "  total %.3e particle-steps and %.3g s of static solves = %.3g CPU hours (%.3g "
                "still to run) at %.3g particle-steps/s per process (%s)\n",
                total, solve_seconds_at(solves, throughput), seconds / 3600.0, stale_seconds / 3600.0, throughput,
                measured ? "measured now, one thread of this build" : "given");
  o << line;
  o << "  (shears exact; generate, compress, find_phic and linear estimated: src/dag/Cost.h)\n";
  return o.str();
}

}  // namespace fj::dag
