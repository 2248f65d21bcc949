#include "dag/Cost.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "dag/Plan.h"

namespace fj::dag {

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

std::string cost_report(const Plan& plan, double throughput, bool measured) {
  std::ostringstream o;
  char line[200];
  o << "cost of preset " << plan.preset << " (" << plan.paths.params.string() << "):\n";
  std::snprintf(line, sizeof line, "  %-12s %6s %6s %14s %14s %10s\n", "stage", "runs", "stale",
                "particle-steps", "stale p-steps", "CPU hours");
  o << line;
  double total = 0.0, solves = 0.0, seconds = 0.0, stale_seconds = 0.0;
  std::map<std::string, double> stage_seconds;
  for (const Job& j : plan.jobs) {
    const double s = job_seconds(j, throughput);
    seconds += s;
    stage_seconds[j.stage] += s;
    if (!std::filesystem::exists(plan.artifact(j))) stale_seconds += s;
  }
  for (const StageCost& c : cost_by_stage(plan)) {
    const double hours = stage_seconds[c.stage] / 3600.0;
    std::snprintf(line, sizeof line, "  %-12s %6zu %6zu %14.3e %14.3e %10.3g\n", c.stage.c_str(),
                  c.runs, c.stale, c.particle_steps, c.stale_particle_steps, hours);
    o << line;
    total += c.particle_steps;
    solves += c.solve_seconds;
  }
  std::snprintf(line, sizeof line,
                "  total %.3e particle-steps and %.3g s of static solves = %.3g CPU hours (%.3g "
                "still to run) at %.3g particle-steps/s per process (%s)\n",
                total, solve_seconds_at(solves, throughput), seconds / 3600.0,
                stale_seconds / 3600.0, throughput,
                measured ? "measured now, one thread of this build" : "given");
  o << line;
  o << "  (shears exact; generate, compress, find_phic and linear estimated: src/dag/JobCost.h)\n";
  return o.str();
}

std::string paper_omega_report(const params::Params& preset, double throughput) {
  constexpr double kPaperOmega = 1e-4;
  const double omega = preset.real("shear.omega");
  const double cycles = static_cast<double>(preset.integer("shear.cycles"));
  const double n = static_cast<double>(preset.integer("generate.N"));
  // shear_steps scales as N / omega; the preset's own point, moved to the paper's omega and N.
  auto minutes = [&](double disks, double w) {
    return shear_steps(preset) * (disks / n) * (omega / w) / throughput / 60.0;
  };
  char line[300];
  std::snprintf(line, sizeof line,
                "  one G point (shear.cycles = %g): %.3g CPU min at this preset's omega = %g, N = %g; "
                "at the paper's omega = 1e-4: %.3g CPU min at N = 4000, %.3g at N = 1000 (at this "
                "rate)\n",
                cycles, minutes(n, omega), omega, n, minutes(4000, kPaperOmega),
                minutes(1000, kPaperOmega));
  return line;
}

}  // namespace fj::dag
