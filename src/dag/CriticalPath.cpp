#include "dag/CriticalPath.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "dag/JobCost.h"
#include "dag/Plan.h"

namespace fj::dag {

CriticalPath critical_path(const Plan& plan, double particle_steps_per_second, bool only_stale) {
  const std::size_t n = plan.jobs.size();
  std::vector<double> finish(n, 0.0);  // the earliest a job can end, on enough cores
  std::vector<std::size_t> via(n, n);  // the input it waits for longest; n: none
  CriticalPath path;
  for (std::size_t i = 0; i < n; ++i) {
    const Job& job = plan.jobs[i];
    const bool done = only_stale && std::filesystem::exists(plan.artifact(job));
    const double own = done ? 0.0 : job_seconds(job, particle_steps_per_second);
    path.work_seconds += own;
    double start = 0.0;
    for (const std::string& key : job.inputs) {
      const std::size_t in = plan.job_of_key.at(key);
      if (in >= i) throw std::logic_error("plan: job " + job.label + " comes before its input");
      if (finish[in] > start) {
        start = finish[in];
        via[i] = in;
      }
    }
    finish[i] = start + own;
  }
  if (n == 0) return path;
  std::size_t last =
      static_cast<std::size_t>(std::max_element(finish.begin(), finish.end()) - finish.begin());
  path.path_seconds = finish[last];
  for (std::size_t j = last; j != n; j = via[j]) path.chain.push_back(j);
  std::reverse(path.chain.begin(), path.chain.end());
  return path;
}

double wall_lower_bound(const CriticalPath& path, std::size_t cores) {
  return std::max(path.path_seconds, path.work_seconds / static_cast<double>(cores));
}

double greedy_upper_bound(const CriticalPath& path, std::size_t cores) {
  const double p = static_cast<double>(cores);
  return path.work_seconds / p + (1.0 - 1.0 / p) * path.path_seconds;
}

namespace {

std::string hours(double seconds) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g h", seconds / 3600.0);
  return s;
}

std::string bounds_line(const CriticalPath& path, std::size_t cores) {
  const std::string n = std::to_string(cores);
  return "at least " + hours(wall_lower_bound(path, cores)) + " (longest chain " +
         hours(path.path_seconds) + ", work / cores " +
         hours(path.work_seconds / static_cast<double>(cores)) + "), at most " +
         hours(greedy_upper_bound(path, cores)) + " with make -j" + n;
}

}  // namespace

std::string wall_clock_report(const Plan& plan, double particle_steps_per_second,
                              std::size_t cores) {
  if (cores == 0) throw std::invalid_argument("the wall clock needs at least one core");
  const CriticalPath all = critical_path(plan, particle_steps_per_second);
  const CriticalPath stale = critical_path(plan, particle_steps_per_second, true);
  std::ostringstream o;
  o << "  wall clock on " << cores << " core(s), one job per core: " << bounds_line(all, cores)
    << "\n";
  if (stale.work_seconds != all.work_seconds)
    o << "  still to run on " << cores << " core(s): " << bounds_line(stale, cores) << "\n";
  o << "  longest chain (" << all.chain.size() << " jobs):";
  for (std::size_t k = 0; k < all.chain.size(); ++k) {
    const Job& job = plan.jobs[all.chain[k]];
    o << (k == 0 ? " " : " -> ") << job.label << " ("
      << hours(job_seconds(job, particle_steps_per_second)) << ")";
  }
  o << "\n";
  return o.str();
}

}  // namespace fj::dag
